#pragma once
// The die and the press protocol of a scenario card (DESIGN 3.1), shared by both solvers.
#include <optional>

namespace granpress {

struct Die {
    double diameter = 0.0;  // m
    double radius() const { return 0.5 * diameter; }
};

struct Fill {
    std::optional<long> particle_count;  // DEM: number of granules
    std::optional<double> fill_height;   // m, alternative to particle_count
};

struct Protocol {
    std::optional<double> target_pressure;  // Pa, upper-punch (axial) pressure at which loading stops
    std::optional<double> target_density;   // relative density at which loading stops
    double punch_speed = 0.0;               // m/s (DEM)
    bool unload = true;
    bool reload = false;
    double dwell = 0.0;  // s; the rate-independent effective medium ignores it (DESIGN 1.6)
};

// Unloading ends when the axial pressure falls below this fraction of its peak, in both solvers
// (DESIGN 1.6: near-lateral contacts stay closed almost to λ = 1, so zero pressure has no root).
inline constexpr double unloading_end_fraction = 1e-4;

}  // namespace granpress
