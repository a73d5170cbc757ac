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

// Everything a contact remembers between steps, one typed history per law. `Real`: double for one
// contact, Lanes for one contact per lane (core/lanes.hpp), here and below.
template <class Real>
struct BasicContactHistory {
    contact::BasicNormalHistory<Real> normal;
    contact::BasicTangentialHistory<Real> tangential;
    contact::BasicRollingHistory<Real> rolling;

    MaskOf<Real> empty() const { return normal.max_overlap <= 0.0; }
};
using ContactHistory = BasicContactHistory<double>;

// Which history fields a run's laws read: a Hertz contact never has an unloading branch, and
// without rolling friction the rolling spring is zero (evaluate_contact). A loop over contacts in
// lanes gathers and stores only these.
struct HistoryFields {
    bool branch = true, rolling = true;
};

// Lane by lane from history_of(l) (a ContactHistory): first the maximum overlap alone, which tells
// the contacts that may act from those apart for good ...
template <class Real, class HistoryOf>
[[gnu::always_inline]] inline Real gather_max_overlap(HistoryOf&& history_of) {
    return gather<Real>([&](std::size_t l) { return history_of(l).normal.max_overlap; });
}
// ... then the rest of `h`, for contacts that may act.
template <class Real, class HistoryOf>
[[gnu::always_inline]] inline void gather_rest_of_history(BasicContactHistory<Real>& h, HistoryOf&& history_of,
                                                          HistoryFields fields) {
    if (fields.branch)
        h.normal.branch = {gather<Real>([&](std::size_t l) { return history_of(l).normal.branch.unloading_radius; }),
                           gather<Real>([&](std::size_t l) { return history_of(l).normal.branch.plastic_overlap; })};
    h.tangential = {gather_vec3<Real>([&](std::size_t l) { return history_of(l).tangential.force; }),
                    gather<Real>([&](std::size_t l) { return history_of(l).tangential.stiffness; })};
    if (fields.rolling)
        h.rolling.torque = gather_vec3<Real>([&](std::size_t l) { return history_of(l).rolling.torque; });
}

// Lane l of `lanes` into `h`, field by field: copied whole, the history went through the stack and was
// read back in halves (see evaluate_contact). Fields the laws do not read keep their value.
template <class Real>
[[gnu::always_inline]] inline void store_lane(ContactHistory& h, const BasicContactHistory<Real>& lanes, std::size_t l,
                                              HistoryFields fields) {
    h.normal.max_overlap = lane(lanes.normal.max_overlap, l);
    if (fields.branch) {
        h.normal.branch.unloading_radius = lane(lanes.normal.branch.unloading_radius, l);
        h.normal.branch.plastic_overlap = lane(lanes.normal.branch.plastic_overlap, l);
    }
    h.tangential.force = lane(lanes.tangential.force, l);
    h.tangential.stiffness = lane(lanes.tangential.stiffness, l);
    h.rolling.torque = fields.rolling ? lane(lanes.rolling.torque, l) : Vec3{};
}

// Where lane l of a block leaves its contact: the history `h` updated from the lanes' `history` and
// the regime to record. A lane that is no candidate (apart, no history) leaves `h` as it is, an
// expired one (DESIGN 1.2: apart by more than g_hist) empties it; both count as separated.
template <class Real>
[[gnu::always_inline]] inline contact::Regime settle_lane(ContactHistory& h, const BasicContactHistory<Real>& history,
                                                          const contact::RegimeOf<Real>& regime,
                                                          const MaskOf<Real>& candidate, const MaskOf<Real>& expired,
                                                          std::size_t l, HistoryFields fields) {
    if (!lane(candidate, l)) return contact::Regime::separated;
    if (lane(expired, l)) {
        h = {};
        return contact::Regime::separated;
    }
    store_lane(h, history, l, fields);
    return contact::regime_in_lane<Real>(regime, l);
}

// Relative motion of the first body against the second over the last step.
template <class Real>
struct BasicContactKinematics {
    BasicVec3<Real> normal;               // unit, from the first body towards the second
    Real overlap = 0.0;                   // δ
    Real approach_speed = 0.0;            // (v1 − v2)·n, positive when closing
    BasicVec3<Real> slip_increment;       // displacement of the first body's contact point against the second's
    BasicVec3<Real> relative_angular_velocity;  // ω1 − ω2
};
using ContactKinematics = BasicContactKinematics<double>;

// What one evaluation gives besides the updated history (which evaluate_contact writes in place:
// returning it inside the outcome cost a 168-byte zero fill and copy per contact and step).
template <class Real>
struct BasicContactOutcome {
    Real normal_force = 0.0;             // law force + damping, ≥ 0, pushes the bodies apart
    BasicVec3<Real> tangential_force;    // on the first body
    BasicVec3<Real> rolling_torque;      // on the first body (the second gets −M)
    Real bound_stiffness = 0.0;          // kn,el + 3.5 kt for the Gershgorin bound (DESIGN 1.7)
    contact::RegimeOf<Real> regime = contact::regime_value<Real>(contact::Regime::separated);
    MaskOf<Real> sliding{false};

    // Force on the first body.
    BasicVec3<Real> force_on_first(const BasicVec3<Real>& n) const { return tangential_force - normal_force * n; }
};
using ContactOutcome = BasicContactOutcome<double>;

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
template <class Real>
[[gnu::always_inline]] inline BasicContactOutcome<Real> evaluate_contact(const contact::BasicContactLaw<Real>& law,
                                                                         BasicContactHistory<Real>& history,
                                                                         const BasicContactKinematics<Real>& k,
                                                                         const Real& effective_mass,
                                                                         double damping_ratio, double dt) {
    using std::sqrt;
    BasicContactOutcome<Real> out;
    const contact::BasicNormalState<Real> s = contact::evaluate_normal(law.normal, k.overlap, history.normal);
    history.normal = s.history;
    out.regime = s.regime;
    // Apart: the springs carry nothing; the normal history stays until g_hist (DESIGN 1.2).
    const MaskOf<Real> separated = s.regime == contact::regime_value<Real>(contact::Regime::separated);
    if (all(separated)) {
        history.tangential = {};
        history.rolling = {};
        return out;
    }
    // The elastic (unloading) stiffness 2E*a, never the plastic slope (DESIGN 1.7).
    const Real kn_elastic = 2.0 * law.normal.effective_modulus * s.contact_radius;
    Real fn = s.force;
    if (damping_ratio > 0.0)
        fn = max_of(Real(0.0), fn + 2.0 * damping_ratio * sqrt(effective_mass * kn_elastic) * k.approach_speed);
    out.normal_force = fn;
    const contact::BasicTangentialState<Real> t = contact::evaluate_tangential(
        law.tangential, history.tangential, k.normal, k.slip_increment, s.contact_radius, s.force);
    out.tangential_force = t.force;
    out.sliding = t.sliding;
    // Field by field: copied whole, the spring went through the stack and was read back in 16-byte
    // halves of 8-byte stores (failed store forwarding, ~15 % of the engine's pair loop).
    history.tangential.force = t.force;
    history.tangential.stiffness = t.history.stiffness;
    const MaskOf<Real> rolls = law.rolling.friction > 0.0;
    if (any(rolls)) {
        const contact::BasicRollingState<Real> r =
            contact::evaluate_rolling(law.rolling, history.rolling, k.normal, k.relative_angular_velocity,
                                      k.relative_angular_velocity * dt, s.stiffness, s.force);
        out.rolling_torque = select(rolls, r.torque, BasicVec3<Real>{});
        history.rolling.torque = select(rolls, r.history.torque, BasicVec3<Real>{});
    } else {
        history.rolling = {};
    }
    out.bound_stiffness = kn_elastic + sphere_rotation_factor * t.history.stiffness;
    if (any(separated)) {  // some lanes only (one contact returned above)
        const Real zero(0.0);
        const BasicVec3<Real> none{};
        out.normal_force = select(separated, zero, out.normal_force);
        out.tangential_force = select(separated, none, out.tangential_force);
        out.rolling_torque = select(separated, none, out.rolling_torque);
        out.bound_stiffness = select(separated, zero, out.bound_stiffness);
        out.sliding = out.sliding && !separated;
        history.tangential.force = select(separated, none, history.tangential.force);
        history.tangential.stiffness = select(separated, zero, history.tangential.stiffness);
        history.rolling.torque = select(separated, none, history.rolling.torque);
    }
    return out;
}

}  // namespace granpress::dem
