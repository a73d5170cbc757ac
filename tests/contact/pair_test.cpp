// Pair properties (DESIGN 1.1) and the per-particle δe rule (DESIGN 1.3).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "granpress/contact/pair.hpp"
#include "granpress/contact/same_material_pairs.hpp"
#include "random_materials.hpp"

using namespace granpress;
using namespace granpress::contact;
using Catch::Matchers::WithinRel;

TEST_CASE("Effective radius, modulus and mass of particle-particle, punch and die-wall contacts", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < 200; ++i) {
        Material a = random.material(), b = random.material();
        const double ra = random.radius(), rb = random.radius();
        const auto p = particle_pair(a, ra, b, rb);
        REQUIRE_THAT(1.0 / p.effective_radius, WithinRel(1.0 / ra + 1.0 / rb, 1e-14));
        const double inv_e = (1 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                             (1 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus;
        REQUIRE_THAT(1.0 / p.effective_modulus, WithinRel(inv_e, 1e-14));
        const double inv_g = (2 - a.poisson_ratio) / a.shear_modulus() + (2 - b.poisson_ratio) / b.shear_modulus();
        REQUIRE_THAT(1.0 / p.effective_shear_modulus, WithinRel(inv_g, 1e-14));
        REQUIRE(p.yield_pressure == std::min(a.yield_pressure, b.yield_pressure));
        const double ma = sphere_mass(a, ra), mb = sphere_mass(b, rb);
        REQUIRE_THAT(p.effective_mass, WithinRel(ma * mb / (ma + mb), 1e-14));
        REQUIRE_THAT(p.max_plastic_overlap, WithinRel(2.0 * std::min(a.max_plastic_indentation_ratio * ra,
                                                                     b.max_plastic_indentation_ratio * rb), 1e-14));

        const auto punch = particle_flat_wall(a, ra);
        REQUIRE(punch.effective_radius == ra);
        REQUIRE_THAT(punch.effective_modulus, WithinRel(a.young_modulus / (1 - a.poisson_ratio * a.poisson_ratio), 1e-14));
        REQUIRE(punch.effective_mass == sphere_mass(a, ra));
        REQUIRE(punch.sliding_friction == a.wall_friction);
        REQUIRE_THAT(punch.max_plastic_overlap, WithinRel(a.max_plastic_indentation_ratio * ra, 1e-14));

        // Concave cylinder: geometric mean of the principal relative radii R·Rd/(Rd−R) and R.
        const double rd = ra * random.uniform(3.0, 100.0);
        const auto die = particle_die_wall(a, ra, rd);
        REQUIRE_THAT(die.effective_radius, WithinRel(std::sqrt(ra * rd / (rd - ra) * ra), 1e-14));
        REQUIRE(die.effective_radius > ra);
        REQUIRE_THAT(die.max_plastic_overlap, WithinRel(a.max_plastic_indentation_ratio * ra, 1e-14));

        a.delta_e_rule = DeltaERule::effective_radius;
        REQUIRE_THAT(particle_flat_wall(a, ra).max_plastic_overlap,
                     WithinRel(a.max_plastic_indentation_ratio * ra, 1e-14));
        // Equal spheres: the effective-radius rule gives κe R/2, the per-particle rule 2κe R.
        const auto same = particle_pair(a, ra, a, ra);
        REQUIRE_THAT(same.max_plastic_overlap, WithinRel(0.5 * a.max_plastic_indentation_ratio * ra, 1e-14));
    }
}

TEST_CASE("SameMaterialPairs gives particle_pair's doubles bit for bit", "[contact]") {
    test::RandomMaterials random;
    auto same_bits = [](const PairProperties& x, const PairProperties& y) {
        return x.effective_radius == y.effective_radius && x.effective_modulus == y.effective_modulus &&
               x.effective_shear_modulus == y.effective_shear_modulus && x.effective_mass == y.effective_mass &&
               x.yield_pressure == y.yield_pressure && x.max_plastic_overlap == y.max_plastic_overlap &&
               x.sliding_friction == y.sliding_friction && x.rolling_friction == y.rolling_friction &&
               x.history_gap == y.history_gap;
    };
    int checked = 0;
    for (int i = 0; i < 200; ++i) {
        Material m = random.material();
        m.history_gap_ratio = random.uniform(0.01, 0.1);
        for (DeltaERule rule : {DeltaERule::per_particle, DeltaERule::effective_radius}) {
            m.delta_e_rule = rule;
            const SameMaterialPairs pairs(m);
            for (int k = 0; k < 20; ++k) {
                const double ra = random.radius(), rb = random.radius();
                REQUIRE(same_bits(pairs(ra, rb), particle_pair(m, ra, m, rb)));
                REQUIRE(same_bits(pairs(ra, ra), particle_pair(m, ra, m, ra)));
                ++checked;
            }
        }
    }
    CHECK(checked == 8000);
}

// The DEM engine evaluates wall contacts one per lane (dem/simulation.cpp): each lane of WallPairs
// must hold the doubles of the scalar call, which particle_flat_wall and particle_die_wall make.
TEST_CASE("WallPairs over lanes gives each lane the scalar call's doubles", "[contact][lanes]") {
    test::RandomMaterials random;
    auto check_lanes = [](const BasicPairProperties<Lanes>& lanes, std::size_t l, const PairProperties& one) {
        CHECK(lane(lanes.effective_radius, l) == one.effective_radius);
        CHECK(lane(lanes.effective_modulus, l) == one.effective_modulus);
        CHECK(lane(lanes.effective_shear_modulus, l) == one.effective_shear_modulus);
        CHECK(lane(lanes.effective_mass, l) == one.effective_mass);
        CHECK(lane(lanes.yield_pressure, l) == one.yield_pressure);
        CHECK(lane(lanes.max_plastic_overlap, l) == one.max_plastic_overlap);
        CHECK(lane(lanes.sliding_friction, l) == one.sliding_friction);
        CHECK(lane(lanes.rolling_friction, l) == one.rolling_friction);
        CHECK(lane(lanes.history_gap, l) == one.history_gap);
    };
    for (int i = 0; i < 200; ++i) {
        Material m = random.material();
        m.history_gap_ratio = random.uniform(0.01, 0.1);
        m.delta_e_rule = i % 2 ? DeltaERule::per_particle : DeltaERule::effective_radius;
        const double die_radius = random.uniform(2e-3, 2e-2);
        const WallPairs walls(m);
        std::array<double, lane_count> radius{};
        for (double& r : radius) r = random.radius();
        const Lanes radii([&](auto l) { return radius[l]; });
        const auto flat = walls.flat(radii);
        const auto die = walls.die(radii, die_radius);
        for (std::size_t l = 0; l < lane_count; ++l) {
            check_lanes(flat, l, particle_flat_wall(m, radius[l]));
            check_lanes(die, l, particle_die_wall(m, radius[l], die_radius));
        }
    }
}
