#pragma once
// The time step of a bed (DESIGN 1.7): a fraction of the Rayleigh time of the smallest sphere,
// with the (scaled) density. The per-particle Gershgorin bound is checked while running
// (Simulation::stable_time_step): a single-contact criterion is not enough in a dense bed.
#include <cmath>
#include <numbers>

#include "granpress/material/material.hpp"

namespace granpress::dem {

// T_R = π R_min √(ρ/G) / (0.1631 ν + 0.8766).
inline double rayleigh_time(const Material& m, double min_radius, double density_scaling) {
    return std::numbers::pi * min_radius * std::sqrt(density_scaling * m.true_density / m.shear_modulus()) /
           (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace granpress::dem
