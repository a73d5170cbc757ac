// The engine's cheap skip test for walls against the geometry it stands in for: clearly_apart may
// say "apart" only where wall_geometry's overlap is ≤ −gap, and must say it for spheres well inside.
// The step asks it with gap 0; the wall lists with gap two skins.
#include <catch2/catch.hpp>

#include <cmath>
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
