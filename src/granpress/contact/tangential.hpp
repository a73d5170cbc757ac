#pragma once
// Tangential force: Mindlin–Deresiewicz as modified by Di Renzo & Di Maio (seed eq. 6), in
// incremental form with a Coulomb cap (DESIGN 1.4). Stateless kernel; typed history.
#include <cmath>

#include "granpress/contact/pair.hpp"
#include "granpress/core/vec3.hpp"

namespace granpress::contact {

// `Real`: double for one contact, Lanes for one contact per lane (core/lanes.hpp).
template <class Real>
struct BasicTangentialLaw {
    Real stiffness_per_radius = 0.0;  // (16/3) G*: kt = this · a
    Real friction = 0.0;              // μs (μw on walls)
};
using TangentialLaw = BasicTangentialLaw<double>;

// The stored tangential spring: its force on the first body, and the kt it was built with.
template <class Real>
struct BasicTangentialHistory {
    BasicVec3<Real> force;
    Real stiffness = 0.0;
};
using TangentialHistory = BasicTangentialHistory<double>;

template <class Real>
struct BasicTangentialState {
    BasicVec3<Real> force;
    MaskOf<Real> sliding = false;
    BasicTangentialHistory<Real> history;
};
using TangentialState = BasicTangentialState<double>;

template <class Real>
[[gnu::always_inline]] inline BasicTangentialLaw<Real> make_tangential_law(const BasicPairProperties<Real>& pair) {
    return {(16.0 / 3.0) * pair.effective_shear_modulus, pair.sliding_friction};
}

// kt = (16/3) G* a with a the contact radius of the current normal branch, so kt → 0 as Fn → 0.
template <class Real>
[[gnu::always_inline]] inline Real tangential_stiffness(const BasicTangentialLaw<Real>& law,
                                                        const Real& contact_radius) {
    return law.stiffness_per_radius * contact_radius;
}

// One step of the spring. `normal` is the current unit normal; `slip_increment` the relative
// tangential displacement of the first body against the second at the contact during the step.
template <class Real>
[[gnu::always_inline]] inline BasicTangentialState<Real> evaluate_tangential(
    const BasicTangentialLaw<Real>& law, const BasicTangentialHistory<Real>& history, const BasicVec3<Real>& normal,
    const BasicVec3<Real>& slip_increment, const Real& contact_radius, const Real& normal_force) {
    using std::sqrt;
    using Mask = MaskOf<Real>;
    BasicVec3<Real> force = history.force;
    // Rotate the spring into the current tangent plane, keeping its magnitude.
    const Real magnitude2 = norm2(force);
    force -= dot(force, normal) * normal;
    const Real projected2 = norm2(force);
    const Mask tilted = projected2 > 0.0;
    if (any(tilted)) force = select(tilted, force * sqrt(magnitude2 / projected2), force);
    const Real stiffness = tangential_stiffness(law, contact_radius);
    // A falling kt must lower the stored force with it, or unloading would create energy.
    const Mask softening = stiffness < history.stiffness;
    if (any(softening)) force = select(softening, force * (stiffness / history.stiffness), force);
    const BasicVec3<Real> tangential_increment = slip_increment - dot(slip_increment, normal) * normal;
    force -= stiffness * tangential_increment;
    const Real limit = law.friction * normal_force;
    const Real force2 = norm2(force);
    const Mask sliding = force2 > limit * limit;
    if (any(sliding))
        force = select(sliding, force * select(force2 > 0.0, limit / sqrt(force2), Real(0.0)), force);
    return {force, sliding, {force, stiffness}};
}

}  // namespace granpress::contact
