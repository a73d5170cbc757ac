#pragma once
// Seeded random materials and radii for the contact tests: laws are checked over many
// parameter sets, not at one point.
#include <random>

#include "granpress/material/material.hpp"

namespace granpress::test {

struct RandomMaterials {
    std::mt19937_64 rng{20261212};

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

    Material material() {
        Material m;
        m.name = "random";
        m.young_modulus = log_uniform(0.5e9, 50e9);
        m.poisson_ratio = uniform(0.0, 0.45);
        m.yield_pressure = log_uniform(10e6, 400e6);
        m.true_density = uniform(800.0, 3000.0);
        m.max_plastic_indentation_ratio = uniform(0.1, 0.4);
        m.sliding_friction = uniform(0.1, 0.8);
        m.rolling_friction = uniform(0.0, 0.2);
        m.wall_friction = uniform(0.05, 0.4);
        return m;
    }
    double radius() { return log_uniform(50e-6, 1e-3); }
};

}  // namespace granpress::test
