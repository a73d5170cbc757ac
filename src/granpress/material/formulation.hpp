#pragma once
// A formulation: a mixture of granular materials by mass fraction. A single material is the
// formulation with one component of fraction 1.
#include <string>
#include <vector>

#include "granpress/material/material.hpp"

namespace granpress {

struct Component {
    Material material;
    double mass_fraction = 1.0;
};

struct Formulation {
    std::string name;
    std::vector<Component> components;

    static Formulation single(const Material& m) { return {m.name, {{m, 1.0}}}; }

    // Share of the solid volume of each component: (w_i/ρ_i) / Σ (w_j/ρ_j). Relative density is
    // mass-based, so a mixture's D counts solid volume through these.
    std::vector<double> volume_fractions() const {
        std::vector<double> out;
        double total = 0.0;
        for (const auto& c : components) {
            out.push_back(c.mass_fraction / c.material.true_density);
            total += out.back();
        }
        for (double& v : out) v /= total;
        return out;
    }

    // Mixture true density 1/Σ (w_i/ρ_i) (masses add, solid volumes add).
    double true_density() const {
        double specific_volume = 0.0, mass = 0.0;
        for (const auto& c : components) {
            specific_volume += c.mass_fraction / c.material.true_density;
            mass += c.mass_fraction;
        }
        return mass / specific_volume;
    }
};

}  // namespace granpress
