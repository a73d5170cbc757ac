#pragma once
// A granular material as the physics sees it: SI values only, already validated (io/ does that).
#include <string>

#include "granpress/material/size_distribution.hpp"

namespace granpress {

// How the maximal plastic overlap δe of a contact follows from κe (DESIGN 1.3).
enum class DeltaERule {
    per_particle,     // each particle indented at most κe·R_i: pair 2·min(κe_i R_i, κe_j R_j), wall κe·R_i
    effective_radius  // δe = κe·R* (the wall's δe is then twice the pair's)
};

enum class NormalModel { hertz, thornton_ning, thornton_ning_capped };
enum class RollingModel { spring_limited, constant_torque };

struct Material {
    std::string name;
    double young_modulus = 0.0;     // E, Pa
    double poisson_ratio = 0.0;     // ν
    double yield_pressure = 0.0;    // Py, Pa (contact yield pressure of the truncated-Hertz law)
    double true_density = 0.0;      // solid density of the granule, kg/m³
    double max_plastic_indentation_ratio = 0.0;  // κe = h_e / R
    DeltaERule delta_e_rule = DeltaERule::per_particle;
    double sliding_friction = 0.0;  // μs, particle–particle
    double rolling_friction = 0.0;  // μr, dimensionless (DESIGN 1.4)
    double wall_friction = 0.0;     // μw, particle–die wall and punches
    double history_gap_ratio = 0.05;  // g_hist / R*: separated contacts forget their history beyond it
    RollingModel rolling = RollingModel::spring_limited;
    SizeDistribution size;

    double shear_modulus() const { return young_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

}  // namespace granpress
