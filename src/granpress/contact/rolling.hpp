#pragma once
// Rolling resistance (DESIGN 1.4): the spring-limited (EPSD) torque by default, or Zhou et al.'s
// constant directional torque that the seed uses.
#include <cmath>

#include "granpress/contact/pair.hpp"
#include "granpress/core/vec3.hpp"
#include "granpress/material/material.hpp"

namespace granpress::contact {

// `Real`: double for one contact, Lanes for one contact per lane (core/lanes.hpp).
template <class Real>
struct BasicRollingLaw {
    RollingModel model = RollingModel::spring_limited;
    Real friction = 0.0;          // μr, dimensionless
    Real effective_radius = 0.0;  // R*
};
using RollingLaw = BasicRollingLaw<double>;

template <class Real>
struct BasicRollingHistory {
    BasicVec3<Real> torque;  // on the first body
};
using RollingHistory = BasicRollingHistory<double>;

template <class Real>
struct BasicRollingState {
    BasicVec3<Real> torque;
    BasicRollingHistory<Real> history;
};
using RollingState = BasicRollingState<double>;

template <class Real>
[[gnu::always_inline]] inline BasicRollingLaw<Real> make_rolling_law(const BasicPairProperties<Real>& pair,
                                                                     RollingModel model) {
    return {model, pair.rolling_friction, pair.effective_radius};
}

template <class Real>
[[gnu::always_inline]] inline BasicRollingState<Real> evaluate_rolling(
    const BasicRollingLaw<Real>& law, const BasicRollingHistory<Real>& history, const BasicVec3<Real>& normal,
    const BasicVec3<Real>& relative_angular_velocity, const BasicVec3<Real>& rotation_increment,
    const Real& normal_stiffness, const Real& normal_force) {
    using std::sqrt;
    using Mask = MaskOf<Real>;
    const Real limit = law.friction * law.effective_radius * normal_force;
    if (law.model == RollingModel::constant_torque) {
        const BasicVec3<Real> rolling = relative_angular_velocity - dot(relative_angular_velocity, normal) * normal;
        const Real speed = norm(rolling);
        const BasicVec3<Real> torque = select(speed > 0.0, rolling * (-limit / speed), BasicVec3<Real>{});
        return {torque, {torque}};
    }
    BasicVec3<Real> torque = history.torque;
    const Real magnitude2 = norm2(torque);
    torque -= dot(torque, normal) * normal;
    const Real projected2 = norm2(torque);
    const Mask tilted = projected2 > 0.0;
    if (any(tilted)) torque = select(tilted, torque * sqrt(magnitude2 / projected2), torque);
    const Real radius2 = law.effective_radius * law.effective_radius;
    const Real stiffness = 2.25 * normal_stiffness * law.friction * law.friction * radius2;
    torque -= stiffness * (rotation_increment - dot(rotation_increment, normal) * normal);
    const Real torque2 = norm2(torque);
    const Mask limited = torque2 > limit * limit;
    if (any(limited))
        torque = select(limited, torque * select(torque2 > 0.0, limit / sqrt(torque2), Real(0.0)), torque);
    return {torque, {torque}};
}

}  // namespace granpress::contact
