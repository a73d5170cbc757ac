#pragma once
// Spheres as a structure of arrays (DESIGN 2): each field is one contiguous array so that the
// integration loops stream through memory. Masses and inertias carry the density scaling.
#include <cstddef>
#include <numbers>
#include <vector>

#include "granpress/core/vec3.hpp"

namespace granpress::dem {

struct Particles {
    std::vector<Vec3> position, velocity, angular_velocity;
    std::vector<Vec3> force, torque;  // of the last force evaluation
    std::vector<double> radius;
    std::vector<double> mass;     // scaled mass S·ρ·(4/3)πR³, kg
    std::vector<double> inertia;  // scaled moment of inertia (2/5) m R², kg m²

    std::size_t size() const { return radius.size(); }

    // `density` is the (scaled) density that sets the inertia.
    void add(const Vec3& x, double r, double density) {
        position.push_back(x);
        velocity.push_back({});
        angular_velocity.push_back({});
        force.push_back({});
        torque.push_back({});
        radius.push_back(r);
        const double m = density * (4.0 / 3.0) * std::numbers::pi * r * r * r;
        mass.push_back(m);
        inertia.push_back(0.4 * m * r * r);
    }

    double solid_volume() const {
        double v = 0.0;
        for (double r : radius) v += (4.0 / 3.0) * std::numbers::pi * r * r * r;
        return v;
    }
};

}  // namespace granpress::dem
