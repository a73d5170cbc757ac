// Node counts proven by doubling (DESIGN 1.6 quadrature): the integrand has kinks in c at every
// cohort's yield and cap, so plain Gauss–Legendre converges at about second order; the default
// resolution must change the pressure by < 0.5 % when both node counts double (issue 3).
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/medium/curve.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {

// Largest relative difference of `a`'s axial pressure from `reference`'s along loading, on the points
// where the reference is above 1 % of its peak (the loading grids are identical: the target is a density).
double largest_loading_change(const Curve& a, const Curve& reference) {
    double worst = 0.0;
    for (std::size_t k = 0; k < std::min(a.points.size(), reference.points.size()); ++k) {
        const CurvePoint &p = a.points[k], &q = reference.points[k];
        if (p.phase != Phase::load || q.axial_pressure < 0.01 * reference.peak_pressure) continue;
        REQUIRE(p.stretch == q.stretch);
        worst = std::max(worst, std::abs(p.axial_pressure / q.axial_pressure - 1.0));
    }
    return worst;
}

// Largest relative change of the axial pressure along loading and of the unloading end.
double doubling_change(const Material& m, MediumSettings s, IntegratorKind kind, double& recovery_change) {
    CurveRequest r;
    r.target_density = 0.98;
    r.unload = true;
    r.points = 200;
    const Curve a = run_curve(build_medium_model(m, s), r, kind);
    s.orientation_nodes *= 2;
    s.gap_nodes *= 2;
    const Curve b = run_curve(build_medium_model(m, s), r, kind);
    recovery_change = std::abs(a.unload_end_stretch - b.unload_end_stretch) / (b.unload_end_stretch - b.peak_stretch);
    return largest_loading_change(a, b);
}

Material sieve_fraction(double friction) {
    Material m = test_material(friction);
    m.size.shape = SizeShape::uniform_by_volume;
    m.size.min_diameter = 200e-6;
    m.size.max_diameter = 710e-6;
    return m;
}

}  // namespace

TEST_CASE("node doubling changes the pressure by < 0.5 % at the default resolution (3 size classes)",
          "[medium][convergence]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.size_classes = 3;  // the defaults and the scenario cards' resolution: 20 orientation × 8 gap nodes
    s.orientation_nodes = orientation_nodes_for(MediumSettings{}, 9);  // automatic, 9 size pair types
    s.gap_nodes = MediumSettings{}.gap_nodes;
    REQUIRE(s.orientation_nodes == 20);
    REQUIRE(s.gap_nodes == 8);
    double recovery = 0.0;
    // Measured 0.33 %, as at 24 nodes (0.48 % at 16; 0.35 % with 32 nodes plain in c and 16 gap nodes
    // equally spaced in D).
    CHECK(doubling_change(sieve_fraction(0.0), s, IntegratorKind::algebraic, recovery) < 5e-3);
    CHECK(recovery < 5e-3);
}

TEST_CASE("monodisperse beds need 40 orientation nodes for < 0.5 % (the cap kink is sharper)",
          "[medium][convergence]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.gap_nodes = MediumSettings{}.gap_nodes;
    double recovery = 0.0;
    // 24 → 48 changes it by about 0.9 % (measured; a size distribution needs only 20): not enough, so the
    // automatic count of a bed of one size is 40 (0.34 %).
    s.orientation_nodes = 24;
    CHECK(doubling_change(test_material(0.0), s, IntegratorKind::algebraic, recovery) > 5e-3);
    s.orientation_nodes = orientation_nodes_for(MediumSettings{}, 1);
    REQUIRE(s.orientation_nodes == 40);
    CHECK(doubling_change(test_material(0.0), s, IntegratorKind::algebraic, recovery) < 5e-3);
    CHECK(recovery < 5e-3);
}

TEST_CASE("node doubling with friction (CVODE), 3 size classes", "[medium][convergence]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 0.0);
    s.size_classes = 3;
    double recovery = 0.0;
    CHECK(doubling_change(sieve_fraction(0.5), s, IntegratorKind::cvode, recovery) < 5e-3);
    CHECK(recovery < 5e-3);
}

// Odeint, cohort by cohort: 2 s at the cards' resolution (it was labelled slow at the former 4896 cohorts);
// [long]: 17 s under the sanitizers, whose run covers odeint's cohort-by-cohort path with smaller cases.
TEST_CASE("node doubling with friction at the cards' full resolution (births, 3 size classes)",
          "[medium][convergence][long]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.size_classes = 3;
    s.gap_nodes = MediumSettings{}.gap_nodes;
    double recovery = 0.0;
    CHECK(doubling_change(sieve_fraction(0.5), s, IntegratorKind::odeint, recovery) < 5e-3);
    CHECK(recovery < 5e-3);
}

TEST_CASE("node doubling with friction at the cards' full resolution, cohort-wise (fast enough for the default suite)",
          "[medium][convergence]") {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.size_classes = 3;
    s.gap_nodes = MediumSettings{}.gap_nodes;
    double recovery = 0.0;
    CHECK(doubling_change(sieve_fraction(0.5), s, IntegratorKind::cohortwise, recovery) < 5e-3);
    CHECK(recovery < 5e-3);
}

TEST_CASE("birth nodes: the young bed's pressure converges at second order in the gap nodes", "[medium][convergence]") {
    // Hertz contacts (smooth in c, so 64 orientation nodes are exact here): the error left is the birth
    // quadrature's, largest just above D0, where the front (D − Db)^{3/2} crosses a cell that holds a
    // large share of the young bed's births. Births equally spaced in D gave a first-order error there
    // (measured 1.8 % at 8 nodes, 0.83 % at 16); cells narrowing as √(Db − D0) give 0.20 % and 0.043 %.
    MediumSettings s = test_settings(NormalModel::hertz, 12.0);
    s.orientation_nodes = 64;
    CurveRequest r;
    r.target_density = 0.9;
    r.unload = false;
    r.points = 60;
    auto curve = [&](int gaps) {
        s.gap_nodes = gaps;
        return run_curve(build_medium_model(test_material(0.0), s), r, IntegratorKind::algebraic);
    };
    const Curve reference = curve(256);
    auto error = [&](int gaps) {
        const Curve a = curve(gaps);
        REQUIRE(a.points.size() == reference.points.size());
        return largest_loading_change(a, reference);
    };
    const double eight = error(8), sixteen = error(16);
    INFO("8 gap nodes: " << eight << ", 16: " << sixteen);
    CHECK(sixteen < 1e-3);
    CHECK(eight > 3.5 * sixteen);  // second order gives 4; the equal cells gave 2.2
}

namespace {
// Largest relative difference of the axial pressure from a 12-node reference along loading (above 1 %
// of the peak), or of the in-die recovery (the unloading end's distance from the peak), whichever is larger.
double size_node_error(NormalModel law, int nodes) {
    MediumSettings s = test_settings(law, 12.0);
    CurveRequest r;
    r.target_density = 0.9;
    r.points = 50;
    auto curve = [&](int n) {
        s.size_classes = n;
        return run_curve(build_medium_model(sieve_fraction(0.0), s), r, IntegratorKind::algebraic);
    };
    const Curve reference = curve(12), a = curve(nodes);
    REQUIRE(a.points.size() == reference.points.size());
    const double worst = largest_loading_change(a, reference);
    const double recovery = a.unload_end_stretch - a.peak_stretch;
    const double reference_recovery = reference.unload_end_stretch - reference.peak_stretch;
    return std::max(worst, std::abs(recovery / reference_recovery - 1.0));
}
}  // namespace

TEST_CASE("size nodes: for Hertz contacts the pair quadrature converges exponentially (the integrand is smooth)",
          "[medium][convergence]") {
    // Every Hertz pair term scales as √R* (Ra + Rb)^{5/2} under affine strain: smooth in both sizes, so
    // the iterated rules converge faster than any power (measured: 1.5e-3 at 3 nodes, 5.4e-7 at 6; a
    // second-order rule, as equal-width classes were, gains a factor 4 from 3 to 6). The outer rule is
    // Gauss–Radau (one degree less than Gauss, which gave 3.4e-4 and 1.4e-7) for the capped law's recovery.
    const double three = size_node_error(NormalModel::hertz, 3), six = size_node_error(NormalModel::hertz, 6);
    CHECK(three < 2e-3);
    CHECK(six < 1e-6);
    CHECK(six < 1e-3 * three);
}

TEST_CASE("size nodes: the capped law, whose per-particle cap has a kink on Ra = Rb, at the default 3 nodes",
          "[medium][convergence]") {
    // The split along the kink keeps every Gauss rule on a smooth part; what remains converges at about
    // third order (the orientation and birth quadratures' own kinks). Measured, frictionless, to D = 0.9
    // and back: at 3 nodes 0.87 % in the loading pressure and 2.1 % in the in-die recovery (the larger;
    // plain Gauss outer rules, without the largest size as a node, gave 1.2 % and 4.7 %), at 6 nodes
    // 0.13 %. The bound guards that figure; the ratio, the order.
    const double three = size_node_error(NormalModel::thornton_ning_capped, 3);
    const double six = size_node_error(NormalModel::thornton_ning_capped, 6);
    INFO("3 nodes: " << three << ", 6 nodes: " << six);
    CHECK(three < 3e-2);
    CHECK(six < 0.125 * three);
}
