#pragma once
// What users quote from a compression curve (DESIGN 1.8): Heckel, Kawakita, in-die elastic
// recovery, and interpolation along the curve. Pure functions of plain vectors; no I/O.
#include <optional>
#include <vector>

namespace granpress::analysis {

// Heckel: ln(1/(1 − D)) = K P + A on the linear part of loading, D < 1 only; Py,Heckel = 1/K.
// The fit window is [low_fraction, high_fraction] × the highest loading pressure with D < 1
// (default 20–80 %: above the rearrangement/first-contact tail, below the final elastic stage).
struct HeckelFit {
    double yield_pressure = 0.0;  // 1/K, Pa
    double slope = 0.0;           // K, 1/Pa
    double intercept = 0.0;       // A
    double min_pressure = 0.0, max_pressure = 0.0;  // the fitted range, Pa
    double r_squared = 0.0;
    std::size_t points = 0;
};
std::optional<HeckelFit> heckel_fit(const std::vector<double>& pressure, const std::vector<double>& density,
                                    double low_fraction = 0.2, double high_fraction = 0.8);

// Kawakita: C = (V0 − V)/V0 = 1 − D0/D = a b P / (1 + b P). Fitted in the linear form
// P/C = P/a + 1/(a b), then checked by a nonlinear least-squares fit of C(P) (Gauss–Newton
// started from the linear estimate). Points with P > 0 and C > 0.
struct KawakitaFit {
    double a = 0.0, b = 0.0;                     // linear form
    double nonlinear_a = 0.0, nonlinear_b = 0.0;  // nonlinear check
    double r_squared = 0.0;                      // of the linear form
    std::size_t points = 0;
    double max_relative_difference() const;      // between the two fits, max over a and b
};
std::optional<KawakitaFit> kawakita_fit(const std::vector<double>& pressure, const std::vector<double>& density,
                                        double initial_density);

// In-die elastic recovery: (H at the end of unloading − H at peak load) / H at peak load.
inline double elastic_recovery(double peak_stretch, double unload_end_stretch) {
    return (unload_end_stretch - peak_stretch) / peak_stretch;
}

// Linear interpolation of y at x along a branch monotone in x (e.g. the loading branch);
// nullopt outside the branch.
std::optional<double> interpolate_monotone(const std::vector<double>& x, const std::vector<double>& y, double at);
inline std::optional<double> pressure_at_density(const std::vector<double>& density,
                                                 const std::vector<double>& pressure, double at) {
    return interpolate_monotone(density, pressure, at);
}
inline std::optional<double> density_at_pressure(const std::vector<double>& pressure,
                                                 const std::vector<double>& density, double at) {
    return interpolate_monotone(pressure, density, at);
}

// The density where the pressure of a loading branch first reaches `at`, linear between samples;
// nullopt if it never does. A DEM branch is not monotone in pressure (rearrangement drops it), so
// this is the first crossing, not a search on a monotone branch.
inline std::optional<double> density_at_first_pressure(const std::vector<double>& pressure,
                                                       const std::vector<double>& density, double at) {
    for (std::size_t i = 1; i < pressure.size() && i < density.size(); ++i)
        if (pressure[i - 1] < at && pressure[i] >= at)
            return density[i - 1] + (density[i] - density[i - 1]) * (at - pressure[i - 1]) / (pressure[i] - pressure[i - 1]);
    return std::nullopt;
}

}  // namespace granpress::analysis
