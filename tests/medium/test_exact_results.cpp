// Exact results of the affine medium (DESIGN 1.5, 1.6): small-strain Hertz stress and the
// transmission ratio K = 1/(2p+1); the finite-strain closed form as a 1-D adaptive integral.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <gsl/gsl_integration.h>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/kinematics.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

TEST_CASE("small-strain Hertz die compaction: σzz = D Z E* ε^{3/2}/(3π) and K = 1/4", "[medium]") {
    const Material m = test_material();
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::hertz));
    const double strain = 1e-6, stretch = 1.0 - strain;
    const BedStress b = frictionless_bed(model, stretch, stretch);
    const double density = 0.64 / stretch;
    const double exact = density * 6.0 * effective_modulus(m) * std::pow(strain, 1.5) / (3.0 * std::numbers::pi);
    // Finite-strain corrections are O(ε) = 1e-6; the c⁵ integrand is exact for 32 Gauss nodes.
    CHECK(b.axial == Approx(exact).epsilon(1e-5));
    CHECK(b.radial / b.axial == Approx(0.25).epsilon(1e-5));
    CHECK(b.coordination == Approx(6.0).epsilon(1e-12));
    CHECK(b.fraction_elastic == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("small-strain fully plastic die compaction: K = 1/3", "[medium]") {
    Material m = test_material();
    m.yield_pressure = 1e4;  // δy/R* ≈ 1e-11: at ε = 1e-4 every contact but the lateral few is deep in the plastic range
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning));
    const double stretch = 1.0 - 1e-4;
    const BedStress b = frictionless_bed(model, stretch, stretch);
    CHECK(b.fraction_plastic == Approx(1.0).epsilon(1e-12));
    CHECK(b.radial / b.axial == Approx(1.0 / 3.0).epsilon(5e-4));
}

namespace {
struct ClosedForm {
    double radius, modulus, stretch;
};
// σzz/(3 D Z0/(8πR³)) integrand: F(δ) |l| cos²θ with all Z0 contacts touching at D0 (DESIGN 1.6).
double closed_form_integrand(double c, void* data) {
    const auto* p = static_cast<const ClosedForm*>(data);
    const double s = stretch_factor(p->stretch, c);
    const double overlap = 2.0 * p->radius * (1.0 - s);
    const double force = (4.0 / 3.0) * p->modulus * std::sqrt(0.5 * p->radius) * std::pow(overlap, 1.5);
    const double cos_theta = p->stretch * c / s;
    return force * 2.0 * p->radius * s * cos_theta * cos_theta;
}
}  // namespace

TEST_CASE("finite-strain Hertz curve equals the closed form (adaptive quadrature in c)", "[medium]") {
    const Material m = test_material();
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::hertz));
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
    for (double stretch : {0.99, 0.9, 0.75}) {
        ClosedForm p{0.5 * m.size.diameter, effective_modulus(m), stretch};
        gsl_function f{closed_form_integrand, &p};
        double integral = 0.0, error = 0.0;
        gsl_integration_qag(&f, 0.0, 1.0, 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &integral, &error);
        const double density = 0.64 / stretch;
        const double r = p.radius;
        const double exact = 3.0 * density * 6.0 / (8.0 * std::numbers::pi * r * r * r) * integral;
        const BedStress b = frictionless_bed(model, stretch, stretch);
        CHECK(b.axial == Approx(exact).epsilon(1e-8));
    }
    gsl_integration_workspace_free(w);
}

TEST_CASE("the tangential force leaves the trace of σ unchanged", "[medium]") {
    const Material m = test_material(0.5);
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped));
    const double stretch = 0.85;
    BedStress without, with;
    for (const Cohort& c : model.cohorts) {
        const CohortPoint p = evaluate_cohort(model.pairs[0], c, {}, stretch);
        add_cohort(without, c, p, 0.0);
        add_cohort(with, c, p, 0.3 * p.normal.force);
    }
    finish_bed(without, model, 0.64 / stretch);
    finish_bed(with, model, 0.64 / stretch);
    CHECK(with.axial > without.axial * 1.01);  // friction does carry axial load
    CHECK(with.axial + 2.0 * with.radial == Approx(without.axial + 2.0 * without.radial).epsilon(1e-13));
}

TEST_CASE("closed-form breakpoint stretch reaches the requested overlap", "[medium]") {
    const double two_r = 400e-6, r = 410e-6, c = 0.7;
    for (double target : {0.0, 1e-6, 2e-5}) {
        const double l = stretch_at_overlap(two_r, r, c, target);
        REQUIRE(std::isfinite(l));
        CHECK(affine_overlap(two_r, r, l, c) == Approx(target).margin(1e-18));
    }
    CHECK(std::isnan(stretch_at_overlap(two_r, r, 0.0, 0.0)));  // lateral pairs never close
}

TEST_CASE("a near-lateral cohort's overlap keeps its digits (no cancellation in δ = 2R − r s)", "[medium]") {
    const MediumModel model = build_medium_model(test_material(), test_settings(NormalModel::thornton_ning_capped));
    const PairType& pair = model.pairs.front();
    for (double c : {1e-3, 1e-2, 0.3}) {
        Cohort cohort;
        cohort.orientation_cosine = c;
        cohort.initial_distance = pair.contact_distance;  // touching at D0
        for (double stretch : {0.999, 0.9, 0.7}) {
            // The reference in long double, through the identity 1 − s = (1 − λ²)c²/(1 + s) (r = 2R here):
            // the plain difference would cancel ~9 of long double's 19 digits at c = 1e-3.
            const long double l = stretch, cl = c, r = cohort.initial_distance;
            const long double s = std::sqrt(1.0L - (1.0L - l * l) * cl * cl);
            const double exact = static_cast<double>(r * (1.0L - l * l) * cl * cl / (1.0L + s));
            const double overlap = evaluate_cohort(pair, cohort, {}, stretch).overlap;
            INFO("c = " << c << ", λ = " << stretch << ", relative error " << (overlap - exact) / exact);
            CHECK(std::abs(overlap - exact) <= 2e-15 * exact);
        }
    }
}
