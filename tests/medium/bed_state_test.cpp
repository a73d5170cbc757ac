// A sweep's shared orientation nodes (bed_state.hpp) against the one-cohort evaluation: the same
// doubles, so that the cohort-wise march, the integrators' right-hand side and the event functions
// decide on the same numbers wherever they evaluate a cohort.
#include <catch2/catch.hpp>

#include <vector>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/stick_integral.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {

void require_same(const CohortPoint& a, const CohortPoint& b) {
    REQUIRE(a.overlap == b.overlap);
    REQUIRE(a.branch_length == b.branch_length);
    REQUIRE(a.cos_theta == b.cos_theta);
    REQUIRE(a.sin_theta == b.sin_theta);
    REQUIRE(a.overlap_rate == b.overlap_rate);
    REQUIRE(a.slip_rate == b.slip_rate);
    REQUIRE(a.normal.force == b.normal.force);
    REQUIRE(a.normal.stiffness == b.normal.stiffness);
    REQUIRE(a.normal.contact_radius == b.normal.contact_radius);
    REQUIRE(a.normal.regime == b.normal.regime);
    REQUIRE(a.tangential_stiffness == b.tangential_stiffness);
}

}  // namespace

TEST_CASE("a sweep's orientation nodes give the one-cohort evaluation's doubles, with and without the history update",
          "[medium]") {
    // A size distribution (several pair types per orientation node) with births (gap nodes).
    Material m = test_material(0.5);
    m.size.shape = SizeShape::uniform_by_volume;
    m.size.min_diameter = 200e-6;
    m.size.max_diameter = 710e-6;
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.size_classes = 3;
    s.orientation_nodes = 20;
    s.gap_nodes = 8;
    const MediumModel model = build_medium_model(m, s);
    REQUIRE(model.cohorts.size() > 5 * model.orientation_cosines.size());
    std::vector<OrientationPoint> nodes;
    std::vector<OrientationPoint> at_peak;
    long points = 0, plastic = 0, unloading = 0;
    for (const double peak : {0.9, 0.75, 0.6}) {
        orientation_points(model, peak, at_peak);
        for (const double stretch : {1.0, 0.97, 0.83, 0.6, peak + 0.5 * (1.0 - peak)}) {
            orientation_points(model, stretch, nodes);
            for (const Cohort& c : model.cohorts) {
                const PairType& pair = model.pairs[static_cast<std::size_t>(c.pair)];
                const std::size_t j = static_cast<std::size_t>(c.orientation);
                REQUIRE(model.orientation_cosines[j] == c.orientation_cosine);
                // Loading from the initial bed (no history) and unloading from the peak (its history).
                const contact::NormalHistory histories[2] = {
                    {}, evaluate_cohort(pair, c, {}, at_peak[j]).normal.history};
                for (const contact::NormalHistory& h : histories) {
                    const CohortPoint one = evaluate_cohort(pair, c, h, stretch);
                    const CohortPoint swept = evaluate_cohort(pair, c, h, nodes[j]);
                    require_same(swept, one);
                    REQUIRE(swept.normal.history.max_overlap == one.normal.history.max_overlap);
                    REQUIRE(swept.normal.history.branch.unloading_radius == one.normal.history.branch.unloading_radius);
                    const CohortPoint in_phase = evaluate_cohort_in_phase(pair, c, h, nodes[j]);
                    require_same(in_phase, one);
                    REQUIRE(in_phase.normal.history.max_overlap == h.max_overlap);
                    // The stick quadrature's overlap (cohort_overlap) is the same double as the point's,
                    // so a cohort's state may keep it from one node to the next.
                    const CohortGeometry g = cohort_geometry(pair.contact_distance, c.initial_distance, c.orientation_cosine);
                    REQUIRE(cohort_overlap(g, stretch) == one.overlap);
                    plastic += one.normal.regime == contact::Regime::plastic;
                    unloading += one.normal.regime == contact::Regime::unloading;
                    ++points;
                }
            }
        }
    }
    CHECK(points == 3 * 5 * 2 * static_cast<long>(model.cohorts.size()));
    CHECK(plastic > 100);    // the branch whose history update the in-phase evaluation skips
    CHECK(unloading > 100);  // and the peak's histories in use
}
