#include "granpress/analysis/compaction_summary.hpp"

#include <algorithm>
#include <cmath>

#include "granpress/analysis/linear_fit.hpp"

namespace granpress::analysis {

std::optional<HeckelFit> heckel_fit(const std::vector<double>& pressure, const std::vector<double>& density,
                                    double low_fraction, double high_fraction) {
    double top = 0.0;
    for (std::size_t i = 0; i < pressure.size(); ++i)
        if (density[i] < 1.0) top = std::max(top, pressure[i]);
    if (!(top > 0.0)) return std::nullopt;
    std::vector<double> x, y;
    for (std::size_t i = 0; i < pressure.size(); ++i) {
        const double p = pressure[i], d = density[i];
        if (d >= 1.0 || p < low_fraction * top || p > high_fraction * top) continue;
        x.push_back(p);
        y.push_back(std::log(1.0 / (1.0 - d)));
    }
    const LinearFit f = fit_line(x, y);
    if (f.points < 3 || !(f.slope > 0.0)) return std::nullopt;
    HeckelFit h;
    h.slope = f.slope;
    h.intercept = f.intercept;
    h.yield_pressure = 1.0 / f.slope;
    h.min_pressure = *std::min_element(x.begin(), x.end());
    h.max_pressure = *std::max_element(x.begin(), x.end());
    h.r_squared = f.r_squared;
    h.points = f.points;
    return h;
}

double KawakitaFit::max_relative_difference() const {
    return std::max(std::abs(nonlinear_a - a) / std::abs(a), std::abs(nonlinear_b - b) / std::abs(b));
}

std::optional<KawakitaFit> kawakita_fit(const std::vector<double>& pressure, const std::vector<double>& density,
                                        double initial_density) {
    std::vector<double> p, c, p_over_c;
    for (std::size_t i = 0; i < pressure.size(); ++i) {
        const double engineering = 1.0 - initial_density / density[i];
        if (pressure[i] <= 0.0 || engineering <= 0.0) continue;
        p.push_back(pressure[i]);
        c.push_back(engineering);
        p_over_c.push_back(pressure[i] / engineering);
    }
    const LinearFit f = fit_line(p, p_over_c);
    if (f.points < 3 || !(f.slope > 0.0) || !(f.intercept > 0.0)) return std::nullopt;
    KawakitaFit k;
    k.a = 1.0 / f.slope;
    k.b = f.slope / f.intercept;
    k.r_squared = f.r_squared;
    k.points = f.points;
    // Gauss–Newton on C = a b P/(1 + b P) in (a, log b): b spans decades, log keeps it positive.
    double a = k.a, log_b = std::log(k.b);
    for (int it = 0; it < 100; ++it) {
        double jaa = 0.0, jab = 0.0, jbb = 0.0, ra = 0.0, rb = 0.0;
        const double b = std::exp(log_b);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double q = 1.0 + b * p[i];
            const double model = a * b * p[i] / q;
            const double da = b * p[i] / q;
            const double dlogb = a * b * p[i] / (q * q);  // ∂C/∂b · b
            const double r = c[i] - model;
            jaa += da * da;
            jab += da * dlogb;
            jbb += dlogb * dlogb;
            ra += da * r;
            rb += dlogb * r;
        }
        const double det = jaa * jbb - jab * jab;
        if (!(std::abs(det) > 0.0)) break;
        const double step_a = (jbb * ra - jab * rb) / det, step_b = (jaa * rb - jab * ra) / det;
        a += step_a;
        log_b += step_b;
        if (std::abs(step_a) < 1e-14 * std::abs(a) && std::abs(step_b) < 1e-14) break;
    }
    k.nonlinear_a = a;
    k.nonlinear_b = std::exp(log_b);
    return k;
}

std::optional<double> interpolate_monotone(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t i = 1; i < x.size(); ++i) {
        const double lo = std::min(x[i - 1], x[i]), hi = std::max(x[i - 1], x[i]);
        if (at < lo || at > hi) continue;
        if (hi == lo) return y[i];
        return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
    }
    return std::nullopt;
}

}  // namespace granpress::analysis
