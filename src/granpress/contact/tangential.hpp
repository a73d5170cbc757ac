#pragma once
// Tangential force: Mindlin–Deresiewicz as modified by Di Renzo & Di Maio (seed eq. 6), in
// incremental form with a Coulomb cap (DESIGN 1.4). Stateless kernel; typed history.
#include <cmath>

#include "granpress/contact/pair.hpp"
#include "granpress/core/vec3.hpp"

namespace granpress::contact {

struct TangentialLaw {
    double stiffness_per_radius = 0.0;  // (16/3) G*: kt = this · a
    double friction = 0.0;              // μs (μw on walls)
};

// The stored tangential spring: its force on the first body, and the kt it was built with.
struct TangentialHistory {
    Vec3 force;
    double stiffness = 0.0;
};

struct TangentialState {
    Vec3 force;
    bool sliding = false;
    TangentialHistory history;
};

inline TangentialLaw make_tangential_law(const PairProperties& pair) {
    return {(16.0 / 3.0) * pair.effective_shear_modulus, pair.sliding_friction};
}

// kt = (16/3) G* a with a the contact radius of the current normal branch, so kt → 0 as Fn → 0.
inline double tangential_stiffness(const TangentialLaw& law, double contact_radius) {
    return law.stiffness_per_radius * contact_radius;
}

// One step of the spring. `normal` is the current unit normal; `slip_increment` the relative
// tangential displacement of the first body against the second at the contact during the step.
inline TangentialState evaluate_tangential(const TangentialLaw& law, const TangentialHistory& history,
                                           const Vec3& normal, const Vec3& slip_increment,
                                           double contact_radius, double normal_force) {
    Vec3 force = history.force;
    // Rotate the spring into the current tangent plane, keeping its magnitude.
    const double magnitude2 = norm2(force);
    force -= dot(force, normal) * normal;
    const double projected2 = norm2(force);
    if (projected2 > 0.0) force *= std::sqrt(magnitude2 / projected2);
    const double stiffness = tangential_stiffness(law, contact_radius);
    // A falling kt must lower the stored force with it, or unloading would create energy.
    if (stiffness < history.stiffness) force *= stiffness / history.stiffness;
    const Vec3 tangential_increment = slip_increment - dot(slip_increment, normal) * normal;
    force -= stiffness * tangential_increment;
    const double limit = law.friction * normal_force;
    const double force2 = norm2(force);
    bool sliding = false;
    if (force2 > limit * limit) {
        force *= force2 > 0.0 ? limit / std::sqrt(force2) : 0.0;
        sliding = true;
    }
    return {force, sliding, {force, stiffness}};
}

}  // namespace granpress::contact
