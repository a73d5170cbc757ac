// The closed-form and quadrature stick solutions (stick_integral.hpp) against GSL adaptive quadrature
// of the ODE's own rates (bed_state.hpp: du/dλ = slip_rate, dT/dλ = −kt du/dλ).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/kinematics.hpp"
#include "granpress/medium/stick_integral.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {

struct Rate {
    const PairType* pair;
    const Cohort* cohort;
    contact::NormalHistory history;
    bool stiffness;  // true: kt du/dλ (loading); false: du/dλ
};

// The ODE's rates through the shared law, with the overlap written without cancellation
// (δ = (2R − r) + r (1 − λ²)c²/(1 + s)): near-lateral pairs overlap by ~1e-7 of 2R, where D − r·s
// keeps only half the digits and adaptive quadrature stalls on the noise.
double rate(double stretch, void* data) {
    const auto* r = static_cast<const Rate*>(data);
    const double c = r->cohort->orientation_cosine, distance = r->cohort->initial_distance;
    const double s = stretch_factor(stretch, c);
    const double overlap = (r->pair->contact_distance - distance) + distance * (1.0 - stretch * stretch) * c * c / (1.0 + s);
    const double slip_rate = distance * c * current_sine(orientation_sine(c), s);
    if (!r->stiffness) return slip_rate;
    const contact::NormalState n = contact::evaluate_normal(r->pair->law.normal, overlap, r->history);
    return contact::tangential_stiffness(r->pair->law.tangential, n.contact_radius) * slip_rate;
}

// ∫_to^from of the rate, split at the given stretches (kinks of kt at onset, δm, δe).
double adaptive(Rate r, double from, double to, std::vector<double> splits) {
    gsl_set_error_handler_off();
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
    std::vector<double> points{to};
    for (double s : splits)
        if (std::isfinite(s) && s > to && s < from) points.push_back(s);
    points.push_back(from);
    std::sort(points.begin(), points.end());
    gsl_function f{rate, &r};
    double result = 0.0, error = 0.0;
    gsl_integration_qagp(&f, points.data(), points.size(), 0.0, 1e-13, 1000, w, &result, &error);
    gsl_integration_workspace_free(w);
    return result;
}

}  // namespace

TEST_CASE("unloading: ξ falls by the closed-form sliding displacement r b asinh(λc/b)", "[medium][stick]") {
    const MediumModel model = build_medium_model(test_material(0.5), test_settings(NormalModel::thornton_ning_capped, 12.0));
    const PairType& pair = model.pairs[0];
    double worst = 0.0;
    for (const Cohort& c : model.cohorts) {
        const CohortGeometry g = cohort_geometry(pair.contact_distance, c.initial_distance, c.orientation_cosine);
        for (auto [a, b] : {std::pair{0.62, 0.95}, std::pair{0.8, 0.8000001}, std::pair{0.7, 1.0}, std::pair{0.7, 0.703},
                              std::pair{0.9, 0.91}}) {
            const double closed = tangential_displacement_change(g, a, stretch_factor(a, g.cosine), b,
                                                                 stretch_factor(b, g.cosine));
            const double exact = adaptive({&pair, &c, {}, false}, b, a, {});
            worst = std::max(worst, std::abs(closed - exact) / std::max(std::abs(exact), 1e-300));
        }
    }
    CHECK(worst < 1e-12);
}

TEST_CASE("loading: the stick increment in w = √(δ − δ0) is at rounding across onset, δm and the cap", "[medium][stick]") {
    const MediumModel model = build_medium_model(test_material(0.5), test_settings(NormalModel::thornton_ning_capped, 12.0));
    const PairType& pair = model.pairs[0];
    const contact::NormalLaw& law = pair.law.normal;
    double worst = 0.0;
    int pieces = 0;
    for (const Cohort& c : model.cohorts) {
        const CohortGeometry g = cohort_geometry(pair.contact_distance, c.initial_distance, c.orientation_cosine);
        // Virgin loading from first touch, and reloading after unloading from a deep stretch (the
        // unloading branch up to δm, the plastic line to δe, the cap branch beyond).
        for (const double previous : {1.0, 0.7}) {
            const contact::NormalHistory h =
                previous < 1.0 ? evaluate_cohort(pair, c, {}, previous).normal.history : contact::NormalHistory{};
            const double touch = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine,
                                                    contact::touching_overlap(law, h));
            const double rejoin = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine, h.max_overlap);
            const double cap = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine,
                                                  law.max_plastic_overlap);
            for (auto [from, to] : {std::pair{1.0, 0.62}, std::pair{0.9, 0.897}, std::pair{0.75, 0.6}, std::pair{0.9, 0.8973},
                                    std::pair{0.8, 0.797}, std::pair{0.7, 0.697}, std::pair{0.65, 0.647}}) {
                const double a = cohort_overlap(g, from), b = cohort_overlap(g, to);
                long evaluations = 0;
                const double quadrature = loading_stick_increment(g, law, pair.cap_branch, h,
                                                                  branch_roots(law, pair.cap_branch, h),
                                                                  pair.law.tangential.stiffness_per_radius, a, b,
                                                                  stick_panels(to - from), evaluations);
                const double exact = adaptive({&pair, &c, h, true}, from, to, {touch, rejoin, cap});
                if (exact == 0.0) {
                    CHECK(quadrature == 0.0);
                    continue;
                }
                ++pieces;
                worst = std::max(worst, std::abs(quadrature / exact - 1.0));
            }
        }
    }
    CHECK(pieces > 500);
    // Measured: ≤ 1e-12 (≤ 6e-13 on scan-interval spans); 5e-11 for the first-touch increment of the
    // most lateral pair (c = 0.0014, 2e-9 N), where the reference itself loses digits.
    CHECK(worst < 1e-10);
}

TEST_CASE("loading quadrature: the packed node pairs and end roots are the scalar doubles", "[medium][stick]") {
    // symmetric_pair and roots_above take two nodes in one SSE2 root and division: IEEE, so the same
    // doubles as tangent_at_overlap and std::sqrt node by node (the curves are cmp-identical with them).
    std::vector<double> cosines{1e-3, 0.05, 0.3, 0.7, 0.999999};
    long mismatches = 0, cases = 0;
    for (const double c : cosines) {
        for (const double gap : {0.0, 2e-6, 4e-5}) {
            const CohortGeometry g = cohort_geometry(4e-4, 4e-4 + gap, c);
            for (const double touching : {0.0, 1e-7, 3e-6}) {
                for (int i = 1; i <= 40; ++i) {
                    const double mid = 1e-5 * i * (1.0 + 0.37 * std::sin(i)), offset = 0.3 * mid * std::cos(0.7 * i);
                    auto f = [&](double w) { return w * w * tangent_at_overlap(g, touching + w * w); };
                    const double scalar = f(mid - offset) + f(mid + offset);
                    const double packed = detail::symmetric_pair(g, touching, mid, offset);
                    const double from = touching + (i % 3 == 0 ? -1e-9 : 1e-9) * i, to = from + 1e-8 * i;
                    const auto [w1, w2] = detail::roots_above(touching, from, to);
                    const bool same = std::memcmp(&scalar, &packed, sizeof scalar) == 0 &&
                                      w1 == std::sqrt(std::max(0.0, from - touching)) &&
                                      w2 == std::sqrt(std::max(0.0, to - touching));
                    mismatches += same ? 0 : 1;
                    ++cases;
                }
            }
        }
    }
    CHECK(cases == 1800);
    CHECK(mismatches == 0);
}
