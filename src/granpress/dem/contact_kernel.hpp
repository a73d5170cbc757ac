#pragma once
// One contact of the DEM engine, sphere–sphere or sphere–wall: the shared laws of contact/
// (DESIGN 1.2–1.4) called in a fixed order (normal, damping, tangential, rolling), plus the
// per-contact quantities the engine needs (stability bound; the elastic energy on demand, from what
// a step keeps). No I/O, no allocation.
#include <algorithm>
#include <cmath>

#include "granpress/contact/contact_law.hpp"
#include "granpress/core/vec3.hpp"

namespace granpress::dem {

// Everything a contact remembers between steps, one typed history per law.
struct ContactHistory {
    contact::NormalHistory normal;
    contact::TangentialHistory tangential;
    contact::RollingHistory rolling;

    bool empty() const { return normal.max_overlap <= 0.0; }
};

// Relative motion of the first body against the second over the last step.
struct ContactKinematics {
    Vec3 normal;                 // unit, from the first body towards the second
    double overlap = 0.0;        // δ
    double approach_speed = 0.0; // (v1 − v2)·n, positive when closing
    Vec3 slip_increment;         // displacement of the first body's contact point against the second's
    Vec3 relative_angular_velocity;  // ω1 − ω2
};

// What one evaluation gives besides the updated history (which evaluate_contact writes in place:
// returning it inside the outcome cost a 168-byte zero fill and copy per contact and step).
struct ContactOutcome {
    double normal_force = 0.0;      // law force + damping, ≥ 0, pushes the bodies apart
    Vec3 tangential_force;          // on the first body
    Vec3 rolling_torque;            // on the first body (the second gets −M)
    double bound_stiffness = 0.0;   // kn,el + 3.5 kt for the Gershgorin bound (DESIGN 1.7)
    contact::Regime regime = contact::Regime::separated;
    bool sliding = false;

    // Force on the first body.
    Vec3 force_on_first(const Vec3& n) const { return tangential_force - normal_force * n; }
};

// Recoverable energy of a touching contact from the normal law's force F at overlap δ and the
// updated history: the Hertz-type branch through the current point holds W = (2/5) F (δ − δ0), δ0
// its touching overlap (DESIGN 1.2); the tangential spring holds |Ft|²/(2 kt).
inline double contact_elastic_energy(const contact::NormalLaw& law, double law_force, double overlap,
                                     const ContactHistory& history) {
    double energy = 0.4 * law_force * (overlap - contact::touching_overlap(law, history.normal));
    const double kt = history.tangential.stiffness;
    if (kt > 0.0) energy += 0.5 * norm2(history.tangential.force) / kt;
    return energy;
}

// Solid spheres: m R²/I = 5/2, so the rotational term of DESIGN 1.7's bound is (1 + 5/2) kt.
inline constexpr double sphere_rotation_factor = 3.5;

// `damping_ratio` ζ gives the viscous normal force c·(approach speed), c = 2ζ√(m* kn,el)
// (the optional small bed damping of DESIGN 1.4; zero in collide and in energy tests).
// `history` goes in as the last step left it and comes out updated. Inlined into the engine's
// loops: a pair is one long chain of dependent roots and divisions, and only without a call
// between them can the core overlap one pair's chain with the next (the bench's step on one
// thread: 1377–1439 µs called, 1252–1342 µs inlined; the same bits).
[[gnu::always_inline]] inline ContactOutcome evaluate_contact(const contact::ContactLaw& law,
                                                              ContactHistory& history, const ContactKinematics& k,
                                                              double effective_mass, double damping_ratio, double dt) {
    ContactOutcome out;
    const contact::NormalState s = contact::evaluate_normal(law.normal, k.overlap, history.normal);
    history.normal = s.history;
    out.regime = s.regime;
    if (s.regime == contact::Regime::separated) {
        // Apart: the springs carry nothing; the normal history stays until g_hist (DESIGN 1.2).
        history.tangential = {};
        history.rolling = {};
        return out;
    }
    // The elastic (unloading) stiffness 2E*a, never the plastic slope (DESIGN 1.7).
    const double kn_elastic = 2.0 * law.normal.effective_modulus * s.contact_radius;
    double fn = s.force;
    if (damping_ratio > 0.0) fn = std::max(0.0, fn + 2.0 * damping_ratio * std::sqrt(effective_mass * kn_elastic) * k.approach_speed);
    out.normal_force = fn;
    const contact::TangentialState t = contact::evaluate_tangential(law.tangential, history.tangential, k.normal,
                                                                    k.slip_increment, s.contact_radius, s.force);
    out.tangential_force = t.force;
    out.sliding = t.sliding;
    // Field by field: copied whole, the spring went through the stack and was read back in 16-byte
    // halves of 8-byte stores (failed store forwarding, ~15 % of the engine's pair loop).
    history.tangential.force = t.force;
    history.tangential.stiffness = t.history.stiffness;
    if (law.rolling.friction > 0.0) {
        const contact::RollingState r = contact::evaluate_rolling(law.rolling, history.rolling, k.normal,
                                                                  k.relative_angular_velocity,
                                                                  k.relative_angular_velocity * dt, s.stiffness, s.force);
        out.rolling_torque = r.torque;
        history.rolling = r.history;
    } else {
        history.rolling = {};
    }
    out.bound_stiffness = kn_elastic + sphere_rotation_factor * t.history.stiffness;
    return out;
}

}  // namespace granpress::dem
