// A diverged DEM state is caught, never sampled as if valid (issue 7): non-finite particles,
// spheres through each other, kinetic energy from nowhere — each provoked here.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "granpress/core/error.hpp"
#include "granpress/dem/bed_health.hpp"
#include "granpress/dem/time_step.hpp"
#include "test_material.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {
constexpr double radius = 100e-6;

// Two equal spheres on the x axis, `distance` apart (centres), free of walls and gravity.
Simulation pair_at(double distance, double time_step_factor = 0.05, bool check_stability = true,
                   NormalModel model = NormalModel::thornton_ning_capped) {
    Particles p;
    p.add({0.0, 0.0, 0.0}, radius, test::mcc().true_density);
    p.add({distance, 0.0, 0.0}, radius, test::mcc().true_density);
    EngineSettings es;
    es.time_step = time_step_factor * rayleigh_time(test::mcc(), radius, 1.0);
    es.gravity = {};
    es.skin = 0.2 * radius;
    es.check_stability = check_stability;
    es.normal_model = model;
    DieWalls walls;
    walls.enabled = {false, false, false};
    walls.die_radius = 1.0;
    return Simulation(test::mcc(), es, walls, p);
}

std::string failure(const Simulation& sim, double supplied) {
    try {
        check_bed_health(sim, supplied, 0.0);
    } catch (const NumericalError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("bed health: a valid state passes", "[dem][health]") {
    const Simulation sim = pair_at(2.0 * radius * (1.0 - 1e-3));
    CHECK(failure(sim, sim.elastic_energy()).empty());
}

TEST_CASE("bed health: a non-finite particle is named with its field", "[dem][health]") {
    Simulation sim = pair_at(2.5 * radius);
    sim.particles().velocity[1].y = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(failure(sim, 1.0), Catch::StartsWith("diverged at step 0") && Catch::Contains("particle 1 has a non-finite velocity"));
    sim.particles().velocity[1].y = 0.0;
    sim.particles().position[0].z = std::numeric_limits<double>::infinity();
    CHECK_THAT(failure(sim, 1.0), Catch::Contains("particle 0 has a non-finite position"));
}

TEST_CASE("bed health: spheres overlapping by more than a radius are caught", "[dem][health]") {
    const Simulation sim = pair_at(0.9 * radius, 0.05, false);
    CHECK_THAT(failure(sim, 1e30), Catch::Contains("particles 0 and 1 overlap by 0.00011 m, more than the radius 0.0001 m"));
}

TEST_CASE("bed health: kinetic energy beyond twice the energy supplied is caught", "[dem][health]") {
    Simulation sim = pair_at(2.5 * radius);
    sim.particles().velocity[0].x = 1.0;
    const double kinetic = sim.kinetic_energy();
    CHECK(failure(sim, 0.51 * kinetic).empty());
    CHECK_THAT(failure(sim, 0.49 * kinetic), Catch::Contains("the integration creates energy"));
}

TEST_CASE("bed health: an integration far past its stability bound is stopped as diverged", "[dem][health]") {
    // A head-on collision with a step of 50 Rayleigh times (the engine uses 0.02) and the per-step bound off: the
    // spheres either pass through each other or fly apart with energy they were never given.
    Simulation sim = pair_at(2.0 * radius * 1.01, 50.0, false);
    sim.particles().velocity[0].x = 0.5;
    sim.particles().velocity[1].x = -0.5;
    const double supplied = sim.kinetic_energy();
    std::string message;
    for (int s = 0; s < 2000 && message.empty(); ++s) {
        sim.step();
        message = failure(sim, supplied);
    }
    CHECK_THAT(message, Catch::StartsWith("diverged at step"));
}

TEST_CASE("bed health: an overlap beyond the radius tells a crushed granule from spheres driven through each other",
          "[dem][health]") {
    // At rest under the contact's own force: quasi-static, a crushed granule, not a divergence.
    Simulation rest = pair_at(0.9 * radius, 0.05, false);
    REQUIRE(rest.pairs().normal_force[0] > 0.0);
    CHECK_THAT(failure(rest, 1e30), Catch::StartsWith("stopped at step 0") && Catch::Contains("the granule is crushed, not diverged") &&
                                        Catch::Contains("closes at 0 m/s"));
    // The same overlap closing at a speed whose kinetic energy rivals the contact's work F·δ: driven through.
    Simulation fast = pair_at(0.9 * radius, 0.05, false);
    const double mass = 0.5 * fast.particles().mass[0];  // the pair's effective mass
    const double speed = std::sqrt(2.0 * fast.pairs().normal_force[0] * 1.1 * radius / mass);
    fast.particles().velocity[0].x = 0.5 * speed;
    fast.particles().velocity[1].x = -0.5 * speed;
    CHECK_THAT(failure(fast, 1e30), Catch::StartsWith("diverged at step 0") && Catch::Contains("passed through each other"));
}

TEST_CASE("bed health: a crushed granule under the original law names the law as the cause", "[dem][health]") {
    const std::string law = "The law is the original Thornton–Ning law";
    Simulation capped = pair_at(0.9 * radius, 0.05, false);
    CHECK_THAT(failure(capped, 1e30), Catch::Contains("the granule is crushed") && !Catch::Contains(law));
    Simulation original = pair_at(0.9 * radius, 0.05, false, NormalModel::thornton_ning);
    REQUIRE(original.pairs().normal_force[0] > 0.0);
    CHECK_THAT(failure(original, 1e30), Catch::Contains("the granule is crushed") && Catch::Contains(law));
}
