// The engine's cheap skip test for walls against the geometry it stands in for: clearly_apart may
// say "apart" only where wall_geometry's overlap is ≤ −gap, and must say it for spheres well inside.
// The wall lists ask it with gap two skins; gap 0 is the sharpest case of its margin.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "granpress/dem/walls.hpp"

using namespace granpress;
using namespace granpress::dem;

TEST_CASE("clearly_apart never skips a sphere that touches a wall, or comes within the gap of it", "[dem][walls]") {
    const double gap = GENERATE(0.0, 40e-6);
    DieWalls walls;
    walls.die_radius = 5e-3;
    walls.lower_z = 0.0;
    walls.upper_z = 4e-3;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    long skipped_inside = 0, inside = 0;
    for (int k = 0; k < 200000; ++k) {
        const double radius = 100e-6 + 255e-6 * unit(rng);
        // Centres spread over the die and up to 2 µm past each wall's contact surface, many within
        // rounding of it: r = Rd − R (1 ± 1e-15 ..) and z = R (1 ± ..).
        const double angle = 2.0 * std::acos(-1.0) * unit(rng);
        const double near = k % 2 == 0 ? 2e-6 * (unit(rng) - 0.5) : 1e-18 * (unit(rng) - 0.5);
        const double r = k % 3 == 0 ? (walls.die_radius - radius) * unit(rng) : walls.die_radius - radius - gap + near;
        const double z = k % 3 == 1 ? radius + gap + near : k % 3 == 2 ? walls.upper_z - radius - gap + near : 2e-3;
        const Vec3 x{r * std::cos(angle), r * std::sin(angle), z};
        for (const Wall w : {Wall::die, Wall::lower_punch, Wall::upper_punch}) {
            const double overlap = wall_geometry(walls, w, x, radius).overlap;
            if (clearly_apart(walls, w, x, radius, gap)) REQUIRE(overlap <= -gap);
            if (w == Wall::die && overlap < -gap - 1e-6) {
                ++inside;
                skipped_inside += clearly_apart(walls, w, x, radius, gap);
            }
        }
    }
    CHECK(inside > 10000);
    CHECK(skipped_inside == inside);  // everything a micrometre inside is skipped
}

// The engine evaluates wall contacts one per lane: each lane of wall_geometry<Lanes> must hold the
// scalar call's doubles, on the die's axis too (where the scalar call takes its fixed normal).
TEST_CASE("each lane of wall_geometry<Lanes> gives the scalar call's doubles", "[dem][walls][lanes]") {
    DieWalls walls;
    walls.die_radius = 5e-3;
    walls.lower_z = 1e-4;
    walls.upper_z = 4e-3;
    walls.upper_velocity = -0.01;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto same_bits = [](double a, double b) {
        return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
    };
    long on_axis = 0;
    for (int k = 0; k < 2000; ++k) {
        std::array<Vec3, lane_count> x{};
        std::array<double, lane_count> radius{};
        for (std::size_t l = 0; l < lane_count; ++l) {
            radius[l] = 100e-6 + 255e-6 * unit(rng);
            const double r = (k + l) % 7 == 0 ? 0.0 : walls.die_radius * unit(rng), angle = 6.3 * unit(rng);
            x[l] = {r * std::cos(angle), r * std::sin(angle), walls.upper_z * unit(rng)};
            on_axis += r == 0.0;
        }
        const BasicVec3<Lanes> xs = gather_vec3<Lanes>([&](std::size_t l) { return x[l]; });
        const Lanes radii([&](auto l) { return radius[l]; });
        for (const Wall w : {Wall::die, Wall::lower_punch, Wall::upper_punch}) {
            const BasicWallGeometry<Lanes> lanes = wall_geometry(walls, w, xs, radii);
            for (std::size_t l = 0; l < lane_count; ++l) {
                const WallGeometry one = wall_geometry(walls, w, x[l], radius[l]);
                const Vec3 n = lane(lanes.normal, l), v = lane(lanes.wall_velocity, l);
                CHECK(same_bits(lane(lanes.overlap, l), one.overlap));
                CHECK((same_bits(n.x, one.normal.x) && same_bits(n.y, one.normal.y) && same_bits(n.z, one.normal.z)));
                CHECK((same_bits(v.x, one.wall_velocity.x) && same_bits(v.y, one.wall_velocity.y) &&
                       same_bits(v.z, one.wall_velocity.z)));
            }
        }
    }
    CHECK(on_axis > 0);
}
