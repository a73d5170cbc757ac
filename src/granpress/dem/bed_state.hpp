#pragma once
// What the curve sampler records of a bed at one instant (DESIGN 1.7 outputs). Pressures are
// the normal forces the particles exert on the punches and on the die wall over their areas
// (the die wall's area is its part in contact range, 2π Rd H): compression positive.
#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

struct BedState {
    double time = 0.0;
    double punch_position = 0.0;    // upper punch face, m (the lower one is at z = 0)
    double bed_height = 0.0;        // m
    double relative_density = 0.0;  // solid volume of the undeformed spheres / bed volume
    double upper_punch_pressure = 0.0, lower_punch_pressure = 0.0, die_wall_pressure = 0.0;  // Pa
    double coordination_number = 0.0;             // Z_all = 2 Nc / N (sphere–sphere contacts with force)
    double mechanical_coordination_number = 0.0;  // Thornton: (2Nc − N1)/(N − N0 − N1), rattlers out
    double fraction_elastic = 0.0, fraction_plastic = 0.0, fraction_unloading = 0.0, fraction_capped = 0.0;
    long contacts = 0;  // sphere–sphere contacts with force
    double kinetic_energy = 0.0, elastic_energy = 0.0;  // J
};

BedState measure_bed(const Simulation& sim);

// Inertial number I = γ̇ d √(ρ/P) of die compaction: γ̇ = |punch speed| / H, d the mean
// diameter, ρ the scaled density (I ≪ 1e-3: quasi-static).
double inertial_number(const Simulation& sim, const BedState& s, double mean_diameter);

}  // namespace granpress::dem
