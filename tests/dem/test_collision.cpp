// Exact results of DESIGN 1.5 against the DEM engine's own integration of a head-on impact.
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/dem/collision.hpp"
#include "granpress/dem/impact_theory.hpp"
#include "test_material.hpp"

using namespace granpress;

namespace {
contact::PairProperties pair_for(const Material& m, double radius, bool wall) {
    return wall ? contact::particle_flat_wall(m, radius) : contact::particle_pair(m, radius, m, radius);
}
}  // namespace

TEST_CASE("restitution follows Thornton's formula from vy to 50 vy", "[dem][collide]") {
    const Material& m = test::mcc();
    const double radius = 150e-6;
    for (bool wall : {false, true}) {
        const auto pair = pair_for(m, radius, wall);
        const double vy = dem::impact_theory(pair, NormalModel::thornton_ning_capped, 1.0).yield_velocity;
        for (double ratio : {1.0, 1.0 + 1e-9, 1.0001, 1.01, 1.5, 2.0, 5.0, 10.0, 20.0, 35.0, 50.0}) {
            dem::CollisionSpec spec{radius, ratio * vy, wall, NormalModel::thornton_ning_capped, 4000};
            const dem::CollisionResult r = dem::simulate_collision(m, spec);
            const dem::ImpactTheory t = dem::impact_theory(pair, spec.model, spec.speed);
            INFO("wall " << wall << ", v/vy " << ratio << ": e = " << r.restitution << ", theory " << t.restitution);
            REQUIRE_FALSE(t.capped);
            CHECK(std::abs(r.restitution / t.restitution - 1.0) < 5e-3);
            CHECK(std::abs(r.max_overlap / t.max_overlap - 1.0) < 5e-3);
            CHECK(std::abs(r.contact_duration / t.contact_duration - 1.0) < 5e-3);
            // Momentum: the pair's forces are equal and opposite to round-off.
            if (!wall) CHECK(std::abs(r.momentum_after - r.momentum_before) <= 1e-12 * std::abs(r.momentum_before) + 1e-20);
        }
        // The formula itself: e → 1 at vy and e ≈ 0.44 at 50 vy (monotone in between).
        CHECK(dem::impact_theory(pair, NormalModel::thornton_ning, vy * (1.0 + 1e-12)).restitution == Approx(1.0).epsilon(1e-6));
    }
}

TEST_CASE("below the yield velocity the impact is elastic: e = 1 and the Hertz duration", "[dem][collide]") {
    const Material& m = test::mcc();
    const double radius = 150e-6;
    for (bool wall : {false, true}) {
        const auto pair = pair_for(m, radius, wall);
        const double vy = dem::impact_theory(pair, NormalModel::thornton_ning_capped, 1.0).yield_velocity;
        for (double ratio : {0.1, 0.5, 0.99}) {
            dem::CollisionSpec spec{radius, ratio * vy, wall, NormalModel::thornton_ning_capped, 4000};
            const dem::CollisionResult r = dem::simulate_collision(m, spec);
            const dem::ImpactTheory hertz = dem::impact_theory(pair, NormalModel::hertz, spec.speed);
            CHECK(std::abs(r.restitution - 1.0) < 1e-6);
            CHECK(std::abs(r.contact_duration / hertz.contact_duration - 1.0) < 5e-3);
            CHECK(std::abs(r.max_overlap / hertz.max_overlap - 1.0) < 5e-3);
        }
    }
    // Hertz law at any speed.
    dem::CollisionSpec spec{radius, 3.0, false, NormalModel::hertz, 4000};
    const dem::CollisionResult r = dem::simulate_collision(m, spec);
    const dem::ImpactTheory t = dem::impact_theory(pair_for(m, radius, false), NormalModel::hertz, 3.0);
    CHECK(std::abs(r.restitution - 1.0) < 1e-6);
    CHECK(std::abs(r.contact_duration / t.contact_duration - 1.0) < 5e-3);
}

TEST_CASE("an impact past the maximal plastic overlap rebounds on the capped branch", "[dem][collide]") {
    Material m = test::mcc();
    m.max_plastic_indentation_ratio = 0.002;  // a low cap, so that a moderate impact reaches it
    const double radius = 150e-6;
    const auto pair = pair_for(m, radius, false);
    const double vy = dem::impact_theory(pair, NormalModel::thornton_ning_capped, 1.0).yield_velocity;
    dem::CollisionSpec spec{radius, 30.0 * vy, false, NormalModel::thornton_ning_capped, 4000};
    const dem::ImpactTheory t = dem::impact_theory(pair, spec.model, spec.speed);
    REQUIRE(t.capped);
    const dem::CollisionResult r = dem::simulate_collision(m, spec);
    CHECK(std::abs(r.restitution / t.restitution - 1.0) < 5e-3);
    CHECK(std::abs(r.max_overlap / t.max_overlap - 1.0) < 5e-3);
    // The cap stiffens: more elastic than the uncapped law at the same speed.
    CHECK(t.restitution > dem::impact_theory(pair, NormalModel::thornton_ning, spec.speed).restitution);
}
