#pragma once
// Rolling resistance (DESIGN 1.4): the spring-limited (EPSD) torque by default, or Zhou et al.'s
// constant directional torque that the seed uses.
#include <cmath>

#include "granpress/contact/pair.hpp"
#include "granpress/core/vec3.hpp"
#include "granpress/material/material.hpp"

namespace granpress::contact {

struct RollingLaw {
    RollingModel model = RollingModel::spring_limited;
    double friction = 0.0;          // μr, dimensionless
    double effective_radius = 0.0;  // R*
};

struct RollingHistory {
    Vec3 torque;  // on the first body
};

struct RollingState {
    Vec3 torque;
    RollingHistory history;
};

inline RollingLaw make_rolling_law(const PairProperties& pair, RollingModel model) {
    return {model, pair.rolling_friction, pair.effective_radius};
}

// `relative_angular_velocity` is ω_i − ω_j; `rotation_increment` its integral over the step;
// `normal_stiffness` the current tangent stiffness of the normal law.
inline RollingState evaluate_rolling(const RollingLaw& law, const RollingHistory& history, const Vec3& normal,
                                     const Vec3& relative_angular_velocity, const Vec3& rotation_increment,
                                     double normal_stiffness, double normal_force) {
    const double limit = law.friction * law.effective_radius * normal_force;
    if (law.model == RollingModel::constant_torque) {
        const Vec3 rolling = relative_angular_velocity - dot(relative_angular_velocity, normal) * normal;
        const double speed = norm(rolling);
        const Vec3 torque = speed > 0.0 ? rolling * (-limit / speed) : Vec3{};
        return {torque, {torque}};
    }
    Vec3 torque = history.torque;
    const double magnitude2 = norm2(torque);
    torque -= dot(torque, normal) * normal;
    const double projected2 = norm2(torque);
    if (projected2 > 0.0) torque *= std::sqrt(magnitude2 / projected2);
    const double radius2 = law.effective_radius * law.effective_radius;
    const double stiffness = 2.25 * normal_stiffness * law.friction * law.friction * radius2;
    torque -= stiffness * (rotation_increment - dot(rotation_increment, normal) * normal);
    const double torque2 = norm2(torque);
    if (torque2 > limit * limit) torque *= torque2 > 0.0 ? limit / std::sqrt(torque2) : 0.0;
    return {torque, {torque}};
}

}  // namespace granpress::contact
