#pragma once
// The die (DESIGN 1.7): a concave cylindrical wall of radius Rd around the z axis, a fixed flat
// lower punch and a flat upper punch that moves along z. Each wall can be switched off (free
// collisions, tests). Walls are rigid; the contact geometry is computed here, the force law is
// the shared one of contact/.
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "granpress/core/vec3.hpp"

namespace granpress::dem {

enum class Wall : std::uint8_t { die = 0, lower_punch = 1, upper_punch = 2 };
inline constexpr int wall_count = 3;

inline constexpr std::string_view wall_name(Wall w) {
    switch (w) {
    case Wall::die: return "die_wall";
    case Wall::lower_punch: return "lower_punch";
    case Wall::upper_punch: return "upper_punch";
    }
    return "?";
}

struct DieWalls {
    std::array<bool, wall_count> enabled{true, true, true};
    double die_radius = 0.0;      // Rd, m
    double lower_z = 0.0;         // face of the lower punch, m
    double upper_z = 0.0;         // face of the upper punch, m
    double upper_velocity = 0.0;  // dz/dt of the upper punch, m/s (negative: compressing)

    bool is_on(Wall w) const { return enabled[static_cast<int>(w)]; }
    double area() const { return 3.14159265358979323846 * die_radius * die_radius; }  // punch face
    double height() const { return upper_z - lower_z; }
};

// Geometry of one sphere against one wall (one per lane for `Real` = Lanes): the overlap δ, the
// unit normal from the sphere towards the wall and the wall's velocity at the contact.
template <class Real>
struct BasicWallGeometry {
    Real overlap = 0.0;
    BasicVec3<Real> normal;
    BasicVec3<Real> wall_velocity;
};
using WallGeometry = BasicWallGeometry<double>;

template <class Real>
[[gnu::always_inline]] inline BasicWallGeometry<Real> wall_geometry(const DieWalls& walls, Wall w,
                                                                    const BasicVec3<Real>& x, const Real& radius) {
    using std::sqrt;
    using V = BasicVec3<Real>;
    switch (w) {
    case Wall::die: {
        const Real r = sqrt(x.x * x.x + x.y * x.y);  // not hypot: no overflow here, and 10x cheaper
        // On the axis every direction is as good; the overlap there is negative anyway.
        const V n = select(r > 0.0, V{x.x / r, x.y / r, Real(0.0)}, V{Real(1.0), Real(0.0), Real(0.0)});
        return {r + radius - walls.die_radius, n, {}};
    }
    case Wall::lower_punch: return {walls.lower_z + radius - x.z, {Real(0.0), Real(0.0), Real(-1.0)}, {}};
    case Wall::upper_punch:
        return {x.z + radius - walls.upper_z, {Real(0.0), Real(0.0), Real(1.0)},
                {Real(0.0), Real(0.0), Real(walls.upper_velocity)}};
    }
    return {};
}

// True only where wall_geometry(walls, w, x, radius).overlap ≤ −gap for certain (the sphere's surface
// at least `gap` from the wall), without the die's square root and divisions: there it compares
// squares with a margin of 1e-9 relative (far above their rounding); for a punch it is wall_geometry's
// own overlap, which costs nothing. Most spheres of a bed are inside: the wall lists leave them out
// with this (gap two skins), and the force pass then looks only at the listed ones.
inline bool clearly_apart(const DieWalls& walls, Wall w, const Vec3& x, double radius, double gap) {
    if (w != Wall::die) return wall_geometry(walls, w, x, radius).overlap <= -gap;
    const double inner = walls.die_radius - radius - gap;
    return inner > 0.0 && x.x * x.x + x.y * x.y < (1.0 - 1e-9) * inner * inner;
}

}  // namespace granpress::dem
