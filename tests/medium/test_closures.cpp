// Closures and size classes (DESIGN 1.6): node weights, births, the neighbour shell and the
// pair-contact-frequency rule.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/size_classes.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

TEST_CASE("linear closure: weights sum to Z0 + k (Dlim − D0), Z(D) follows the closure", "[medium][closure]") {
    const MediumModel model = build_medium_model(test_material(), test_settings(NormalModel::thornton_ning_capped, 12.0));
    double total = 0.0;
    for (const Cohort& c : model.cohorts) total += c.weight;
    CHECK(total == Approx(6.0 + 12.0 * (1.0 - 0.64)).epsilon(1e-12));
    const BedStress b = frictionless_bed(model, 0.64 / 0.8, 0.64 / 0.8);
    CHECK(b.coordination == Approx(6.0 + 12.0 * (0.8 - 0.64)).epsilon(1e-12));
    // Born contacts touch at their birth stretch (δ = 0 there).
    for (const Cohort& c : model.cohorts)
        if (c.born) CHECK(std::abs(evaluate_cohort(model.pairs[0], c, {}, c.touch_stretch).overlap) < 1e-15);
}

TEST_CASE("neighbour shell: nodes in u integrate N(r) exactly, contacts form along the axis first", "[medium][closure]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped);
    s.closure.kind = ClosureKind::neighbour_shell;
    s.closure.shell_amplitude = 12.0;
    s.closure.shell_exponent = 0.5;
    s.closure.shell_max_gap = 0.3;
    const MediumModel model = build_medium_model(test_material(), s);
    double shell = 0.0;
    for (const Cohort& c : model.cohorts)
        if (c.initial_distance > model.pairs[0].contact_distance) shell += c.weight;
    // Lateral pairs that never close are dropped, so at most A g_max^α.
    CHECK(shell <= Approx(12.0 * std::sqrt(0.3)).epsilon(1e-12));
    CHECK(shell > 0.5 * 12.0 * std::sqrt(0.3));
    // Z(D) is an output and grows; the first contacts formed are near-axial.
    const double z1 = frictionless_bed(model, 0.95, 0.95).coordination;
    const double z2 = frictionless_bed(model, 0.85, 0.85).coordination;
    CHECK(z1 > 6.0);
    CHECK(z2 > z1);
    // Shell contacts formed by λ = 0.95 lean towards the axis: their mean c is well above the
    // uniform 1/2 (DESIGN 1.6: "contacts form mostly along the axis").
    double weight = 0.0, weighted_cosine = 0.0;
    for (const Cohort& c : model.cohorts)
        if (c.initial_distance > model.pairs[0].contact_distance && c.touch_stretch >= 0.95) {
            weight += c.weight;
            weighted_cosine += c.weight * c.orientation_cosine;
        }
    REQUIRE(weight > 0.0);
    CHECK(weighted_cosine / weight > 0.6);
}

TEST_CASE("surface rule: contact shares sum to 1, equal classes reduce to the monodisperse bed", "[medium][closure]") {
    const ClassSet set = make_class_set({{200e-6, 0.3}, {400e-6, 0.3}, {700e-6, 0.4}});
    const auto pairs = make_pair_types(Formulation::single(test_material()), NormalModel::thornton_ning_capped, set);
    double total = 0.0;
    for (const PairType& p : pairs) total += p.share;
    CHECK(total == Approx(1.0).epsilon(1e-14));
    CHECK(pairs.size() == 6);
    // Two identical classes must give the same stress as one.
    Material one = test_material();
    Material two = one;
    two.size.shape = SizeShape::discrete;
    two.size.classes = {{400e-6, 0.5}, {400e-6, 0.5}};
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    const BedStress a = frictionless_bed(build_medium_model(one, s), 0.8, 0.8);
    const BedStress b = frictionless_bed(build_medium_model(two, s), 0.8, 0.8);
    CHECK(b.axial == Approx(a.axial).epsilon(1e-12));
    CHECK(b.radial == Approx(a.radial).epsilon(1e-12));
}

TEST_CASE("surface rule over sizes: the triangle below the cap kink, counted twice, and mixtures split on their kink line",
          "[medium][closure]") {
    Material m = test_material();
    m.size = SizeDistribution{};
    m.size.shape = SizeShape::uniform_by_volume;
    m.size.min_diameter = 200e-6;
    m.size.max_diameter = 710e-6;
    const auto pairs = make_pair_types(Formulation::single(m), NormalModel::thornton_ning_capped, 3);
    REQUIRE(pairs.size() == 9);  // 3 outer × 3 inner nodes
    double total = 0.0;
    for (const PairType& p : pairs) {
        total += p.share;
        CHECK(p.share > 0.0);
        CHECK(p.radius_b <= p.radius_a);  // below the kink line Rb = Ra
        CHECK(p.radius_b >= 100e-6);
        CHECK(p.radius_a <= 355e-6);
    }
    CHECK(total == Approx(1.0).epsilon(1e-14));
    // From 3 nodes on, the largest size is an outer node (Gauss–Radau: the recovery's last contacts);
    // one node stays at the surface-weighted mean, below it.
    CHECK(std::any_of(pairs.begin(), pairs.end(), [](const PairType& p) { return p.radius_a == 355e-6; }));
    const auto one = make_pair_types(Formulation::single(m), NormalModel::thornton_ning_capped, 1);
    REQUIRE(one.size() == 1);
    CHECK(one.front().radius_a < 0.9 * 355e-6);
    // Two components whose per-particle caps differ (κ 0.22 and 0.11): the kink is at 0.22 Ra = 0.11 Rb.
    Material b = m;
    b.max_plastic_indentation_ratio = 0.11;
    Formulation mix;
    mix.components = {{m, 0.5}, {b, 0.5}};
    const auto mixed = make_pair_types(mix, NormalModel::thornton_ning_capped, 3);
    // 9 + 9 within the components; across, below the line d_b = 2 d_a the outer range [200, 710] µm
    // splits where 2 d_a passes 710 µm (2 × 9 pairs), above it d_a = d_b/2 ≥ 200 µm needs d_b ≥ 400 µm (9).
    CHECK(mixed.size() == 45);
    total = 0.0;
    for (const PairType& p : mixed) {
        total += p.share;
        CHECK(p.share > 0.0);
    }
    CHECK(total == Approx(1.0).epsilon(1e-14));
}
