// The cohort-wise solver (cohort_paths, cohortwise_phase) against the two integrators of the whole-bed
// ODE, the friction quadrature oracle and the frictionless closed form (issue 3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/friction_quadrature.hpp"
#include "medium_test_material.hpp"
#include "monotone_friction_check.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {

CurveRequest load_unload_reload(double pressure) {
    CurveRequest r;
    r.target_pressure = pressure;
    r.unload = true;
    r.reload = true;
    r.points = 60;
    return r;
}

struct Agreement {
    double worst = 0.0;        // largest relative difference of the axial pressure at common points
    std::size_t matched = 0;   // points compared (above 1e-3 of the peak)
    std::size_t phases = 0;    // bit set of the phases compared
};

// Output grids start at the phase starts, which differ by ~1e-11 in λ between solvers: match within 1e-9.
Agreement compare(const Curve& a, const Curve& reference) {
    Agreement out;
    for (const CurvePoint& p : a.points)
        for (const CurvePoint& q : reference.points)
            if (p.phase == q.phase && std::abs(p.stretch - q.stretch) < 1e-9 &&
                q.axial_pressure > 1e-3 * reference.peak_pressure) {
                out.worst = std::max(out.worst, std::abs(p.axial_pressure - q.axial_pressure) / q.axial_pressure);
                ++out.matched;
                out.phases |= 1u << static_cast<unsigned>(p.phase);
            }
    return out;
}

double worst_tangential(const Curve& a, const Curve& b) {
    REQUIRE(a.peak_tangential_force.size() == b.peak_tangential_force.size());
    double largest = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < a.peak_tangential_force.size(); ++k) {
        largest = std::max(largest, std::abs(b.peak_tangential_force[k]));
        worst = std::max(worst, std::abs(a.peak_tangential_force[k] - b.peak_tangential_force[k]));
    }
    return worst / largest;
}

}  // namespace

TEST_CASE("cohortwise = CVODE = Odeint along load–unload–reload with friction", "[medium][cohortwise]") {
    // Monodisperse at the bench's resolution, and three classes with births and a die wall.
    struct Setup {
        int classes;
        double slope;
        DieColumn die;
        int nodes, gaps;
    };
    for (const Setup& setup : {Setup{1, 0.0, {}, 32, 16}, Setup{3, 12.0, {5e-3, 3e-3, 0.2}, 16, 4}}) {
        Material m = test_material(0.5);
        m.wall_friction = setup.die.wall_friction;
        if (setup.classes > 1) {
            m.size.shape = SizeShape::uniform_by_volume;
            m.size.min_diameter = 200e-6;
            m.size.max_diameter = 710e-6;
        }
        MediumSettings s = test_settings(NormalModel::thornton_ning_capped, setup.slope);
        s.size_classes = setup.classes;
        s.orientation_nodes = setup.nodes;
        s.gap_nodes = setup.gaps;
        const MediumModel model = build_medium_model(m, s);
        CurveRequest request = load_unload_reload(200e6);
        request.die = setup.die;
        const Curve fast = run_curve(model, request, IntegratorKind::cohortwise);
        CHECK(fast.stats.name == "cohortwise");
        CHECK(fast.stats.events > 10);
        CHECK(fast.stats.breakpoints > 0);  // cap stops (re-stick without load reversal)
        for (IntegratorKind kind : {IntegratorKind::cvode, IntegratorKind::odeint}) {
            INFO(integrator_name(kind) << ", " << setup.classes << " classes, slope " << setup.slope);
            const Curve reference = run_curve(model, request, kind);
            CHECK(fast.peak_stretch == Approx(reference.peak_stretch).epsilon(1e-8));
            CHECK(fast.unload_end_stretch == Approx(reference.unload_end_stretch).epsilon(1e-8));
            CHECK(fast.points.back().upper_punch_pressure == Approx(200e6).epsilon(1e-12));
            CHECK(worst_tangential(fast, reference) < 1e-6);
            const Agreement a = compare(fast, reference);
            CHECK(a.phases == 7u);  // load, unload and reload compared
            CHECK(a.matched > 150);
            CHECK(a.worst < 1e-6);
        }
    }
}

TEST_CASE("cohortwise with friction: other laws and the neighbour-shell closure agree with CVODE",
          "[medium][cohortwise]") {
    struct Setup {
        NormalModel model;
        ClosureKind closure;
    };
    for (const Setup& setup : {Setup{NormalModel::hertz, ClosureKind::linear},
                               Setup{NormalModel::thornton_ning, ClosureKind::linear},
                               Setup{NormalModel::thornton_ning_capped, ClosureKind::neighbour_shell}}) {
        MediumSettings s = test_settings(setup.model, 12.0);
        s.orientation_nodes = 16;
        s.gap_nodes = 6;
        s.closure.kind = setup.closure;
        s.closure.shell_amplitude = 6.0;
        const MediumModel model = build_medium_model(test_material(0.5), s);
        // The uncapped law stays below 60 MPa up to D = 1.5: load to a density (the phase limit).
        CurveRequest request = load_unload_reload(0.0);
        request.target_pressure.reset();
        request.target_density = 0.9;
        const Curve fast = run_curve(model, request, IntegratorKind::cohortwise);
        const Curve reference = run_curve(model, request, IntegratorKind::cvode);
        INFO("model " << static_cast<int>(setup.model) << ", closure " << static_cast<int>(setup.closure));
        CHECK(fast.peak_stretch == Approx(reference.peak_stretch).epsilon(1e-8));
        CHECK(fast.unload_end_stretch == Approx(reference.unload_end_stretch).epsilon(1e-8));
        CHECK(worst_tangential(fast, reference) < 1e-6);
        const Agreement a = compare(fast, reference);
        CHECK(a.phases == 7u);
        CHECK(a.worst < 1e-6);
    }
}

TEST_CASE("cohortwise, monotone loading: each cohort's tangential force equals the 1-D quadrature in λ",
          "[medium][cohortwise]") {
    for (double mu : {0.5, 3.0}) {
        INFO("mu " << mu);
        const MediumModel model = monotone_friction_model(mu);
        const Curve c = run_curve(model, monotone_loading_request(), IntegratorKind::cohortwise);
        REQUIRE(c.peak_tangential_force.size() == model.cohorts.size());
        const QuadratureAgreement q = against_monotone_quadrature(model, c, mu);
        CHECK(q.sliding > 0);
        CHECK(q.sticking > 0);
        // Both are exact up to the oracle's bisection (1e-15 measured); the integrators pass at 1e-6.
        CHECK(q.worst < 1e-12 * q.largest);
    }
}

TEST_CASE("cohortwise, frictionless: the closed form and CVODE along load–unload–reload", "[medium][cohortwise]") {
    for (double slope : {0.0, 12.0}) {
        INFO("slope " << slope);
        Material m = test_material(0.0);
        const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped, slope));
        CurveRequest request = load_unload_reload(200e6);
        request.reload = false;
        const Curve fast = run_curve(model, request, IntegratorKind::cohortwise);
        const Curve oracle = run_curve(model, request, IntegratorKind::algebraic);
        CHECK(fast.peak_stretch == Approx(oracle.peak_stretch).epsilon(1e-12));
        CHECK(fast.unload_end_stretch == Approx(oracle.unload_end_stretch).epsilon(1e-12));
        const Agreement closed = compare(fast, oracle);
        CHECK(closed.phases == 3u);
        CHECK(closed.matched > 100);
        CHECK(closed.worst < 1e-12);  // the same closed form up to rounding (1e-14 measured)
        CHECK(fast.points.back().punch_work == Approx(oracle.points.back().punch_work).epsilon(1e-9));
        // Reloading: the closed form forgets, as the problem does, the histories of contacts separated
        // by more than g_hist at the reload start (DESIGN 1.2).
        request.reload = true;
        const Curve fast_reload = run_curve(model, request, IntegratorKind::cohortwise);
        const Agreement a = compare(fast_reload, run_curve(model, request, IntegratorKind::cvode));
        CHECK(a.phases == 7u);
        CHECK(a.worst < 1e-9);  // 6e-14 measured: CVODE integrates only the punch work here
        const Agreement b = compare(fast_reload, run_curve(model, request, IntegratorKind::algebraic));
        CHECK(b.phases == 7u);
        CHECK(b.worst < 1e-12);
    }
}
