#pragma once
// Two beds with the same particles, bit for bit: every component of every position, velocity and
// angular velocity (== on doubles: +0.0 and −0.0 agree, NaN never does).
#include "granpress/dem/particles.hpp"

namespace granpress::test {

inline bool same_particles(const dem::Particles& a, const dem::Particles& b) {
    auto same = [](const Vec3& u, const Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same(a.position[i], b.position[i]) || !same(a.velocity[i], b.velocity[i]) ||
            !same(a.angular_velocity[i], b.angular_velocity[i]))
            return false;
    return true;
}

}  // namespace granpress::test
