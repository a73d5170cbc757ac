#include "granpress/medium/medium_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <gsl/gsl_integration.h>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "granpress/medium/kinematics.hpp"
#include "granpress/medium/size_classes.hpp"

namespace granpress::medium {

void gauss_legendre(int count, double a, double b, std::vector<double>& nodes, std::vector<double>& weights) {
    nodes.clear();
    weights.clear();
    gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(count));
    if (!table) throw InputError(fmt::format("cannot build {} Gauss–Legendre nodes", count));
    for (int i = 0; i < count; ++i) {
        double x = 0.0, w = 0.0;
        gsl_integration_glfixed_point(a, b, static_cast<std::size_t>(i), &x, &w, table);
        nodes.push_back(x);
        weights.push_back(w);
    }
    gsl_integration_glfixed_table_free(table);
}

namespace {

// One gap node of the closure, independent of orientation: contacts per particle it stands for
// and either a fixed initial gap (neighbour shell) or a birth density (linear closure).
struct GapNode {
    double weight = 0.0;
    double gap_ratio = 0.0;      // r/(Ra + Rb) − 1
    double birth_density = 0.0;  // > 0: a linear-closure birth at this density
};

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    const auto it = std::upper_bound(x.begin(), x.end(), at);
    if (it == x.begin()) return y.front();
    if (it == x.end()) return y.back();
    const std::size_t k = static_cast<std::size_t>(it - x.begin());
    const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + t * (y[k] - y[k - 1]);
}

std::vector<GapNode> closure_nodes(const MediumSettings& s) {
    const ClosureSettings& c = s.closure;
    std::vector<GapNode> out;
    if (c.kind == ClosureKind::linear) {
        out.push_back({c.initial_coordination, 0.0, 0.0});
        if (c.coordination_slope > 0.0) {
            // Births uniform in D at rate k (DESIGN 1.6), by the midpoint rule in u = √((Db − D0)/(Dlim − D0)).
            // A contact born at Db carries ~ (D − Db)^{3/2}, and its cell's error is largest while the
            // birth front crosses it; relative to the young bed's pressure ~ (D − D0)^{3/2} that error
            // goes as (cell width)/(D − D0). Equal cells in D left 1.1 % at D − D0 ≈ one cell (16 nodes,
            // against a 256² reference); cells narrowing as √(Db − D0) keep it second order (0.14 % there).
            const double range = c.birth_density_limit - s.initial_density, du = 1.0 / s.gap_nodes;
            for (int j = 0; j < s.gap_nodes; ++j) {
                const double u = (j + 0.5) * du;  // Σ 2u du = 1: the weights hold all k (Dlim − D0) births
                out.push_back({c.coordination_slope * range * 2.0 * u * du, 0.0, s.initial_density + range * u * u});
            }
        }
        return out;
    }
    std::vector<double> u, w;
    if (c.table_distance_ratio.empty()) {
        // N(r) = Z0 + A g^α with g = r/2R − 1. dN/dr is singular at contact for α < 1, so the nodes
        // are Gauss–Legendre in u = (N − Z0)/A = g^α (DESIGN 1.6), where the density is flat.
        out.push_back({c.initial_coordination, 0.0, 0.0});
        gauss_legendre(s.gap_nodes, 0.0, std::pow(c.shell_max_gap, c.shell_exponent), u, w);
        for (std::size_t k = 0; k < u.size(); ++k)
            out.push_back({c.shell_amplitude * w[k], std::pow(u[k], 1.0 / c.shell_exponent), 0.0});
        return out;
    }
    // Measured table: nodes uniform (Gauss) in the cumulative count N, gap by inverse interpolation.
    const auto& ratio = c.table_distance_ratio;
    const auto& count = c.table_count;
    out.push_back({count.front(), ratio.front() - 1.0, 0.0});
    gauss_legendre(s.gap_nodes, count.front(), count.back(), u, w);
    for (std::size_t k = 0; k < u.size(); ++k) out.push_back({w[k], interpolate(count, ratio, u[k]) - 1.0, 0.0});
    return out;
}

void check(const MediumSettings& s) {
    if (s.orientation_nodes != 0 && (s.orientation_nodes < 2 || s.orientation_nodes > 1024))
        throw InputError(fmt::format("orientation_nodes = {} is outside [2, 1024] (or 0: automatic)", s.orientation_nodes));
    if (s.gap_nodes < 1 || s.gap_nodes > 1024)
        throw InputError(fmt::format("gap_nodes = {} is outside [1, 1024]", s.gap_nodes));
    if (!(s.initial_density > 0.0 && s.initial_density < 1.0))
        throw InputError(fmt::format("initial_density = {:g} is outside (0, 1)", s.initial_density));
    const ClosureSettings& c = s.closure;
    if (!(c.initial_coordination > 0.0 && c.initial_coordination <= 14.0))
        throw InputError(fmt::format("initial_coordination = {:g} is outside (0, 14]", c.initial_coordination));
    if (c.kind == ClosureKind::linear && c.coordination_slope > 0.0 && c.birth_density_limit <= s.initial_density)
        throw InputError("linear closure: the birth density limit must exceed the initial density");
    if (c.kind == ClosureKind::neighbour_shell && c.table_distance_ratio.empty()) {
        if (!(c.shell_amplitude > 0.0)) throw InputError("neighbour-shell closure: A must be positive");
        if (!(c.shell_exponent > 0.0 && c.shell_exponent <= 4.0))
            throw InputError("neighbour-shell closure: alpha must be in (0, 4]");
        if (!(c.shell_max_gap > 0.0 && c.shell_max_gap <= 1.0))
            throw InputError("neighbour-shell closure: the maximum gap r/2R − 1 must be in (0, 1]");
    }
    if (c.kind == ClosureKind::neighbour_shell && !c.table_distance_ratio.empty()) {
        const auto& r = c.table_distance_ratio;
        const auto& n = c.table_count;
        if (r.size() != n.size() || r.size() < 2)
            throw InputError("neighbour-shell table: needs at least two rows of (r/2R, N)");
        if (std::abs(r.front() - 1.0) > 1e-9) throw InputError("neighbour-shell table: the first row must be r/2R = 1");
        for (std::size_t k = 1; k < r.size(); ++k)
            if (!(r[k] > r[k - 1]) || !(n[k] > n[k - 1]))
                throw InputError(fmt::format("neighbour-shell table: row {} is not strictly increasing in r/2R and N", k + 1));
    }
}

}  // namespace

MediumModel build_medium_model(const Formulation& formulation, const MediumSettings& settings) {
    check(settings);
    MediumModel m;
    m.formulation = formulation;
    m.settings = settings;
    if (settings.closure.kind == ClosureKind::neighbour_shell && !settings.closure.table_count.empty())
        m.settings.closure.initial_coordination = settings.closure.table_count.front();
    m.pairs = make_pair_types(formulation, settings.model, settings.size_classes);
    m.settings.orientation_nodes = orientation_nodes_for(settings, m.pairs.size());
    m.mean_particle_volume = mean_particle_volume(formulation);
    m.particles_per_solid_volume = 1.0 / m.mean_particle_volume;

    std::vector<double> c, wc;
    // ⟨·⟩ over c uniform on [0, 1], by Gauss–Legendre nodes in u with c = 1 − (1 − u)². The axial stress
    // comes mostly from near-axial contacts (at small strain its integrand grows as c⁵), and there the
    // yield and cap kinks sweep first: the map scales the node density by 1/(2√(1 − c)), half near c = 0,
    // ever more towards c = 1 (measured: 24 nodes do what 32 plain ones did). Its Jacobian 2(1 − u) is a
    // polynomial, so smooth integrands (Hertz) keep converging exponentially, and ∫ dc = 1 exactly.
    gauss_legendre(m.settings.orientation_nodes, 0.0, 1.0, c, wc);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const double v = 1.0 - c[k];
        c[k] = 1.0 - v * v;
        wc[k] *= 2.0 * v;
    }
    m.orientation_cosines = c;
    for (const double cosine : c) m.orientation_sines.push_back(orientation_sine(cosine));
    const auto gaps = closure_nodes(m.settings);
    // Per cohort: the cohort, its normal history, its state in the integrators (CVODE keeps a
    // dozen vectors of the state size, Odeint's dense Dormand–Prince as many), its two root
    // functions and the output peaks: 512 bytes bounds it.
    const double cohort_count = static_cast<double>(m.pairs.size() * gaps.size() * c.size());
    require_memory(512.0 * cohort_count,
                   fmt::format("an effective medium of {:.3g} cohorts ({} size pair types x {} gap nodes x {} orientation "
                               "nodes)", cohort_count, m.pairs.size(), gaps.size(), c.size()),
                   "reduce size_classes, gap_nodes or orientation_nodes");
    m.cohorts.reserve(static_cast<std::size_t>(cohort_count));
    for (int p = 0; p < static_cast<int>(m.pairs.size()); ++p) {
        const PairType& pair = m.pairs[static_cast<std::size_t>(p)];
        for (const GapNode& g : gaps) {
            for (std::size_t k = 0; k < c.size(); ++k) {
                Cohort h;
                h.pair = p;
                h.orientation = static_cast<int>(k);
                h.orientation_cosine = c[k];
                h.weight = g.weight * wc[k] * pair.share;
                if (g.birth_density > 0.0) {
                    // Born touching at λb = D0/Db: r = 2R/s(λb, c), so δ = 2R(1 − s(λ,c)/s(λb,c)) (DESIGN 1.6).
                    const double birth_stretch = settings.initial_density / g.birth_density;
                    h.initial_distance = pair.contact_distance / stretch_factor(birth_stretch, c[k]);
                    h.touch_stretch = birth_stretch;
                    h.born = true;
                } else {
                    h.initial_distance = pair.contact_distance * (1.0 + g.gap_ratio);
                    h.touch_stretch = g.gap_ratio == 0.0
                                          ? 1.0
                                          : stretch_at_overlap(pair.contact_distance, h.initial_distance, c[k], 0.0);
                    // Lateral pairs never close under die compaction (DESIGN 1.6): they carry nothing.
                    if (std::isnan(h.touch_stretch)) continue;
                }
                m.cohorts.push_back(h);
            }
        }
    }
    return m;
}

}  // namespace granpress::medium
