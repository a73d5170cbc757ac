// CVODE, Odeint and the closed-form evaluation along whole load–unload curves (issue 3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/friction_quadrature.hpp"
#include "granpress/medium/kinematics.hpp"
#include "medium_test_material.hpp"
#include "monotone_friction_check.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {

CurveRequest load_unload(double pressure) {
    CurveRequest r;
    r.target_pressure = pressure;
    r.unload = true;
    r.points = 60;
    return r;
}

double upper_pressure_at(const MediumModel& model, double stretch, double min_stretch) {
    return frictionless_bed(model, stretch, min_stretch).axial;
}

struct WorkIntegrand {
    const MediumModel* model;
    double min_stretch;  // 0: loading (the history is the current stretch)
};
double work_integrand(double stretch, void* data) {
    const auto* w = static_cast<const WorkIntegrand*>(data);
    return upper_pressure_at(*w->model, stretch, w->min_stretch > 0.0 ? w->min_stretch : stretch);
}

}  // namespace

TEST_CASE("frictionless: CVODE and Odeint agree with the closed-form evaluation along a load–unload curve",
          "[medium][integrators]") {
    const Material m = test_material();
    for (double slope : {0.0, 12.0}) {
        const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped, slope));
        CurveRequest request = load_unload(200e6);
        // The net punch work is a small difference of load and unload work: integrate tightly.
        request.relative_tolerance = 1e-10;
        const Curve oracle = run_curve(model, request, IntegratorKind::algebraic);
        for (IntegratorKind kind : {IntegratorKind::cvode, IntegratorKind::odeint}) {
            INFO(integrator_name(kind) << ", slope " << slope);
            const Curve c = run_curve(model, request, kind);
            CHECK(c.peak_stretch == Approx(oracle.peak_stretch).epsilon(1e-9));
            CHECK(c.peak_pressure == Approx(200e6).epsilon(1e-6));
            CHECK(c.unload_end_stretch == Approx(oracle.unload_end_stretch).epsilon(1e-9));
            double worst = 0.0;
            for (const CurvePoint& p : c.points) {
                const double min_stretch = p.phase == Phase::load ? p.stretch : c.peak_stretch;
                const double exact = upper_pressure_at(model, p.stretch, min_stretch);
                if (exact > 0.0) worst = std::max(worst, std::abs(p.axial_pressure - exact) / exact);
            }
            CHECK(worst < 1e-6);
            // The punch work is really integrated: compare with adaptive quadrature of the closed form.
            // The integrand has kinks at every cohort's yield and cap (loading) and contact loss
            // (unloading): split the quadrature there (closed-form stretches, DESIGN 1.6).
            gsl_set_error_handler_off();
            gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
            std::vector<double> load_points{c.peak_stretch, 1.0}, unload_points{c.peak_stretch, c.unload_end_stretch};
            for (const Cohort& h : model.cohorts) {
                const PairType& pair = model.pairs[0];
                const auto add = [&](std::vector<double>& v, double overlap, double lo, double hi) {
                    const double l = stretch_at_overlap(pair.contact_distance, h.initial_distance, h.orientation_cosine, overlap);
                    if (std::isfinite(l) && l > lo && l < hi) v.push_back(l);
                };
                add(load_points, pair.law.normal.yield_overlap, c.peak_stretch, 1.0);
                add(load_points, pair.law.normal.max_plastic_overlap, c.peak_stretch, 1.0);
                add(load_points, h.born ? 0.0 : -1.0, c.peak_stretch, 1.0);
                const auto at_peak = evaluate_cohort(pair, h, {}, c.peak_stretch).normal.history;
                add(unload_points, contact::touching_overlap(pair.law.normal, at_peak), c.peak_stretch, c.unload_end_stretch);
            }
            std::sort(load_points.begin(), load_points.end());
            std::sort(unload_points.begin(), unload_points.end());
            WorkIntegrand loading{&model, 0.0}, unloading{&model, c.peak_stretch};
            gsl_function f{work_integrand, &loading}, g{work_integrand, &unloading};
            double load_work = 0.0, unload_work = 0.0, error = 0.0;
            gsl_integration_qagp(&f, load_points.data(), load_points.size(), 0.0, 1e-11, 4000, w, &load_work, &error);
            CHECK(error < 1e-9 * load_work);
            gsl_integration_qagp(&g, unload_points.data(), unload_points.size(), 0.0, 1e-11, 4000, w, &unload_work,
                                 &error);
            CHECK(error < 1e-9 * load_work);
            gsl_integration_workspace_free(w);
            CHECK(c.points.back().punch_work == Approx(load_work - unload_work).epsilon(1e-6));
        }
    }
}

TEST_CASE("friction: CVODE and Odeint agree along a load–unload curve", "[medium][integrators]") {
    const Material m = test_material(0.5);
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped, 0.0));
    CurveRequest request = load_unload(200e6);
    request.reload = true;
    const Curve a = run_curve(model, request, IntegratorKind::cvode);
    const Curve b = run_curve(model, request, IntegratorKind::odeint);
    CHECK(a.stats.events > 0);
    CHECK(a.peak_stretch == Approx(b.peak_stretch).epsilon(1e-8));
    CHECK(a.unload_end_stretch == Approx(b.unload_end_stretch).epsilon(1e-8));
    // Friction carries load: the frictional bed is stiffer than the frictionless one at the same λ.
    const MediumModel frictionless = build_medium_model(test_material(0.0), model.settings);
    CHECK(a.peak_stretch > run_curve(frictionless, request, IntegratorKind::algebraic).peak_stretch);
    std::size_t matched = 0;
    double worst = 0.0;
    // Output grids of the unloading and reloading start at the located events, which differ by
    // ~1e-11 in λ between the integrators: match points within 1e-9.
    for (const CurvePoint& p : a.points)
        for (const CurvePoint& q : b.points)
            if (p.phase == q.phase && std::abs(p.stretch - q.stretch) < 1e-9 && p.axial_pressure > 1e-3 * a.peak_pressure) {
                worst = std::max(worst, std::abs(p.axial_pressure - q.axial_pressure) / q.axial_pressure);
                ++matched;
            }
    CHECK(matched > 100);
    CHECK(worst < 1e-6);
}

TEST_CASE("friction, monotone loading: each cohort's tangential force equals the 1-D quadrature in λ",
          "[medium][integrators]") {
    for (double mu : {0.5, 3.0}) {
        const MediumModel model = monotone_friction_model(mu);
        for (IntegratorKind kind : {IntegratorKind::cvode, IntegratorKind::odeint}) {
            INFO(integrator_name(kind) << ", mu " << mu);
            const Curve c = run_curve(model, monotone_loading_request(), kind);
            REQUIRE(c.peak_tangential_force.size() == model.cohorts.size());
            const QuadratureAgreement q = against_monotone_quadrature(model, c, mu);
            CHECK(q.sliding > 0);
            CHECK(q.sticking > 0);  // both kinds of cohort are tested
            CHECK(q.worst < 1e-6 * q.largest);
        }
    }
}

TEST_CASE("friction: cohort-by-cohort integration equals the whole-bed system", "[medium][integrators]") {
    Material m = test_material(0.5);
    m.wall_friction = 0.2;
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.orientation_nodes = 16;
    s.gap_nodes = 4;
    const MediumModel model = build_medium_model(m, s);
    CurveRequest request = load_unload(150e6);
    request.reload = true;
    request.die = DieColumn{5e-3, 3e-3, 0.2};
    for (IntegratorKind kind : {IntegratorKind::cvode, IntegratorKind::odeint}) {
        INFO(integrator_name(kind));
        request.cohort_by_cohort = true;
        const Curve a = run_curve(model, request, kind);
        request.cohort_by_cohort = false;
        const Curve b = run_curve(model, request, kind);
        CHECK(a.peak_stretch == Approx(b.peak_stretch).epsilon(1e-8));
        CHECK(a.unload_end_stretch == Approx(b.unload_end_stretch).epsilon(1e-8));
        REQUIRE(a.peak_tangential_force.size() == b.peak_tangential_force.size());
        double largest = 0.0, worst = 0.0;
        for (std::size_t k = 0; k < a.peak_tangential_force.size(); ++k) {
            largest = std::max(largest, std::abs(b.peak_tangential_force[k]));
            worst = std::max(worst, std::abs(a.peak_tangential_force[k] - b.peak_tangential_force[k]));
        }
        CHECK(worst < 1e-6 * largest);
        std::size_t matched = 0;
        double pressure = 0.0;
        for (const CurvePoint& p : a.points)
            for (const CurvePoint& q : b.points)
                if (p.phase == q.phase && std::abs(p.stretch - q.stretch) < 1e-9 && q.axial_pressure > 1e-3 * b.peak_pressure) {
                    pressure = std::max(pressure, std::abs(p.axial_pressure - q.axial_pressure) / q.axial_pressure);
                    ++matched;
                }
        CHECK(matched > 100);
        CHECK(pressure < 1e-6);
        // Work: the whole bed integrates it, cohort by cohort takes the trapezoid on the 60-point grid
        // (6e-4 here). It was 7e-3 while the phase start took the cohorts' end-of-phase modes.
        CHECK(a.points.back().punch_work == Approx(b.points.back().punch_work).epsilon(2e-3));
    }
}
