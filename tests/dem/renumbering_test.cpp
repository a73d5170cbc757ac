// Renumbering a bed's particles (dem/renumbering.hpp) renames them and nothing else: a renumbered
// engine state steps like the original, particle for particle, to round-off (the per-particle sums
// run in another order), with every pair turned round whose ends swap.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "colliding_cloud.hpp"
#include "same_particles.hpp"
#include "granpress/dem/renumbering.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

// Stepped until the cloud holds pairs and wall contacts with tangential and rolling histories.
Simulation colliding_bed() {
    const test::CollidingCloud c = test::colliding_cloud(11, 200, 0.45, 0.5);  // pressed into contact, fast
    Simulation sim(test::mcc(), c.settings, c.walls, c.particles);
    for (int s = 0; s < 3000; ++s) sim.step();
    return sim;
}

long touching_pairs(const Simulation& sim) {
    const auto& r = sim.pairs().regime;
    return std::count_if(r.begin(), r.end(), [](contact::Regime g) { return g != contact::Regime::separated; });
}

double largest_tangential_force(const Simulation& sim) {
    double f = 0.0;
    for (const auto& h : sim.pairs().history) f = std::max(f, norm(h.tangential.force));
    return f;
}

}  // namespace

TEST_CASE("the spatial order numbers particles by slabs, rows and cells", "[dem][renumbering]") {
    const Simulation sim = colliding_bed();
    const double cell = 150e-6;
    const auto& x = sim.particles().position;
    // Slabs along the axis, rows along y (x for slabs along y), then the last axis.
    const std::array<std::array<int, 3>, 3> keys{{{0, 1, 2}, {1, 0, 2}, {2, 1, 0}}};
    for (int axis = 0; axis < 3; ++axis) {
        INFO("slabs along axis " << axis);
        const auto order = spatial_order(sim.particles(), cell, axis);
        std::vector<std::uint32_t> sorted = order;
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::uint32_t> all(order.size());
        std::iota(all.begin(), all.end(), 0u);
        REQUIRE(sorted == all);  // a permutation
        const auto key = [&](const Vec3& v) {
            const std::array<double, 3> c{v.x, v.y, v.z};
            const auto& k = keys[static_cast<std::size_t>(axis)];
            return std::array<double, 3>{std::floor(c[k[0]] / cell), std::floor(c[k[1]] / cell), std::floor(c[k[2]] / cell)};
        };
        for (std::size_t k = 1; k < order.size(); ++k) CHECK(key(x[order[k - 1]]) <= key(x[order[k]]));
    }
    CHECK_THROWS_AS(spatial_order(sim.particles(), cell, 3), std::invalid_argument);
}

namespace {
// Spheres of radius 0.5 on a unit lattice of nx × ny × nz sites, shuffled.
Particles lattice(int nx, int ny, int nz) {
    std::vector<Vec3> sites;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k) sites.push_back({i + 0.1, j + 0.2, k + 0.3});
    std::mt19937_64 rng(5);
    std::shuffle(sites.begin(), sites.end(), rng);
    Particles p;
    for (const Vec3& at : sites) p.add(at, 0.5, 1.0);
    return p;
}
}  // namespace

TEST_CASE("the slabs run across the bed's smallest section", "[dem][renumbering]") {
    // A sphere straddles the median plane if its centre is within one radius of it: one lattice
    // layer, so the count is the plane's section in sites.
    CHECK(slab_axis(lattice(20, 10, 4)) == 0);  // a low wide bed: section 10 × 4 across x
    CHECK(slab_axis(lattice(10, 20, 4)) == 1);
    CHECK(slab_axis(lattice(4, 5, 30)) == 2);   // a tall column
    CHECK(slab_axis(lattice(6, 6, 6)) == 2);    // a tie keeps z
    CHECK(slab_axis(Particles{}) == 2);
    Particles lost = lattice(20, 10, 4);
    lost.position[7].y = std::numeric_limits<double>::quiet_NaN();
    CHECK(slab_axis(lost) == 2);  // no plane for a position that is not finite: as spatial_order, left alone
}

TEST_CASE("a renumbered bed steps like the original, particle for particle", "[dem][renumbering]") {
    const Simulation original = colliding_bed();
    INFO("touching pairs " << touching_pairs(original) << " of " << original.pairs().size());
    REQUIRE(touching_pairs(original) > 50);
    REQUIRE(largest_tangential_force(original) > 0.0);
    const std::size_t n = original.particles().size();
    std::vector<std::uint32_t> reverse(n), shuffled(n);
    std::iota(reverse.rbegin(), reverse.rend(), 0u);  // every pair's ends swap
    std::iota(shuffled.begin(), shuffled.end(), 0u);
    std::mt19937_64 rng(3);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (const auto& order : {reverse, shuffled, spatial_order(original.particles(), 200e-6, 2), spatial_order(original.particles(), 200e-6, 0)}) {
        Simulation a = original;
        Simulation b(original.material(), renumbered(original.state(), order));
        REQUIRE(b.pairs().size() == a.pairs().size());
        for (int s = 0; s < 200; ++s) {
            a.step();
            b.step();
        }
        // Round-off of sums in another order, grown over 200 steps of a colliding bed: far below
        // what a spring of the wrong sign or a lost history gives (measured: 1e-19 m and 3e-14 of
        // the largest speed; a tangential spring or rolling torque left unturned gives 0.04 to 1).
        double position_error = 0.0, velocity_error = 0.0, spin_error = 0.0, speed = 0.0, spin = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = order[k];
            position_error = std::max(position_error, norm(b.particles().position[k] - a.particles().position[i]));
            velocity_error = std::max(velocity_error, norm(b.particles().velocity[k] - a.particles().velocity[i]));
            spin_error = std::max(spin_error, norm(b.particles().angular_velocity[k] - a.particles().angular_velocity[i]));
            speed = std::max(speed, norm(a.particles().velocity[i]));
            spin = std::max(spin, norm(a.particles().angular_velocity[i]));
            CHECK(b.particles().radius[k] == a.particles().radius[i]);
        }
        CHECK(position_error < 1e-12 * 100e-6);
        CHECK(velocity_error < 1e-12 * speed);
        CHECK(spin_error < 1e-12 * spin);
        REQUIRE(a.wall_force(Wall::upper_punch) > 0.0);  // the punch presses the cloud: the check below can fail
        CHECK(std::abs(b.wall_force(Wall::upper_punch) - a.wall_force(Wall::upper_punch)) <=
              1e-9 * a.wall_force(Wall::upper_punch));
        CHECK(b.time() == a.time());
        CHECK(b.step_count() == a.step_count());
    }
}

TEST_CASE("renumbering in the same order changes no bit, and a wrong order is refused", "[dem][renumbering]") {
    const Simulation original = colliding_bed();
    const std::size_t n = original.particles().size();
    std::vector<std::uint32_t> same(n);
    std::iota(same.begin(), same.end(), 0u);
    Simulation a = original;
    Simulation b(original.material(), renumbered(original.state(), same));
    for (int s = 0; s < 50; ++s) {
        a.step();
        b.step();
    }
    CHECK(test::same_particles(a.particles(), b.particles()));
    std::vector<std::uint32_t> twice = same;
    twice[1] = 0;
    CHECK_THROWS_AS(renumbered(original.state(), twice), std::invalid_argument);
    CHECK_THROWS_AS(renumbered(original.state(), std::vector<std::uint32_t>(n - 1)), std::invalid_argument);
}
