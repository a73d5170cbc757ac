// The closed-form and quadrature stick solutions (stick_integral.hpp) against GSL adaptive quadrature
// of the ODE's own rates (bed_state.hpp: du/dλ = slip_rate, dT/dλ = −kt du/dλ).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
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

namespace {

// Lanes from value_of(l), one cohort per lane.
template <class ValueOf>
Lanes lanes_of(ValueOf&& value_of) {
    return gather<Lanes>(value_of);
}

}  // namespace

TEST_CASE("lanes: a pack's loading increments and unloading changes are the scalar doubles lane by lane",
          "[medium][stick][lanes]") {
    // The cohort-wise march takes packs of lane_count cohorts of one pair type; each lane must give
    // the scalar functions' doubles, including the lanes whose span crosses δm or δe (scalar there).
    const MediumModel model = build_medium_model(test_material(0.5), test_settings(NormalModel::thornton_ning_capped, 12.0));
    const PairType& pair = model.pairs[0];
    const contact::NormalLaw& law = pair.law.normal;
    const double spr = pair.law.tangential.stiffness_per_radius;
    const std::size_t n = model.cohorts.size() - model.cohorts.size() % lane_count;
    long mismatches = 0, cases = 0, crossing = 0;
    for (const double previous : {1.0, 0.7}) {
        std::vector<contact::NormalHistory> history(n);
        for (std::size_t k = 0; k < n; ++k)
            if (previous < 1.0) history[k] = evaluate_cohort(pair, model.cohorts[k], {}, previous).normal.history;
        for (std::size_t first = 0; first < n; first += lane_count) {
            auto cohort = [&](std::size_t l) -> const Cohort& { return model.cohorts[first + l]; };
            auto geometry = [&](std::size_t l) {
                return cohort_geometry(pair.contact_distance, cohort(l).initial_distance, cohort(l).orientation_cosine);
            };
            BasicCohortGeometry<Lanes> g;
            g.contact_distance = Lanes(pair.contact_distance);
            g.initial_distance = lanes_of([&](std::size_t l) { return geometry(l).initial_distance; });
            g.initial_gap = lanes_of([&](std::size_t l) { return geometry(l).initial_gap; });
            g.cosine = lanes_of([&](std::size_t l) { return geometry(l).cosine; });
            g.sine = lanes_of([&](std::size_t l) { return geometry(l).sine; });
            g.inverse_distance = lanes_of([&](std::size_t l) { return geometry(l).inverse_distance; });
            g.inverse_cosine2 = lanes_of([&](std::size_t l) { return geometry(l).inverse_cosine2; });
            g.initial_tangent = lanes_of([&](std::size_t l) { return geometry(l).initial_tangent; });
            const Lanes max_overlap = lanes_of([&](std::size_t l) { return history[first + l].max_overlap; });
            const double infinity = std::numeric_limits<double>::infinity();
            const LaneBranches branches{
                select(max_overlap > law.yield_overlap, select(max_overlap < law.max_plastic_overlap, max_overlap, Lanes(infinity)),
                       Lanes(-infinity)),
                lanes_of([&](std::size_t l) { return std::sqrt(history[first + l].branch.unloading_radius); }),
                lanes_of([&](std::size_t l) { return history[first + l].branch.plastic_overlap; }),
                Lanes(law.max_plastic_overlap), Lanes(std::sqrt(law.effective_radius)),
                Lanes(std::sqrt(pair.cap_branch.unloading_radius)), Lanes(pair.cap_branch.plastic_overlap)};
            for (auto [from, to] : {std::pair{1.0, 0.62}, std::pair{0.9, 0.897}, std::pair{0.8, 0.797},
                                    std::pair{0.7, 0.697}, std::pair{0.7003, 0.6997}, std::pair{0.65, 0.647}}) {
                const int panels = stick_panels(to - from);
                const Lanes a = cohort_overlap(g, Lanes(from)), b = cohort_overlap(g, Lanes(to));
                auto scalar = [&](std::size_t l) {
                    const contact::NormalHistory& h = history[first + l];
                    long unused = 0;
                    return loading_stick_increment(geometry(l), law, pair.cap_branch, h,
                                                   branch_roots(law, pair.cap_branch, h), spr, a[l], b[l], panels, unused);
                };
                long lane_evaluations = 0;
                std::size_t fallbacks = 0;
                const Lanes packed = loading_stick_increment(g, branches, Lanes(spr), a, b, panels, lane_evaluations,
                                                             [&](std::size_t l) { ++fallbacks; return scalar(l); });
                crossing += static_cast<long>(fallbacks);
                const Lanes changed = tangential_displacement_change(g, Lanes(from), stretch_factor(Lanes(from), g.cosine),
                                                                     Lanes(to), stretch_factor(Lanes(to), g.cosine));
                for (std::size_t l = 0; l < lane_count; ++l) {
                    const double one = scalar(l), lane_value = packed[l];
                    const double closed = tangential_displacement_change(
                        geometry(l), from, stretch_factor(from, geometry(l).cosine), to, stretch_factor(to, geometry(l).cosine));
                    const double lane_closed = changed[l];
                    mismatches += std::memcmp(&one, &lane_value, sizeof one) == 0 ? 0 : 1;
                    mismatches += std::memcmp(&closed, &lane_closed, sizeof closed) == 0 ? 0 : 1;
                    // And the overlaps the lanes computed: affine_overlap's doubles.
                    mismatches += a[l] == cohort_overlap(geometry(l), from) && b[l] == cohort_overlap(geometry(l), to) ? 0 : 1;
                    cases += 3;
                }
            }
        }
    }
    CHECK(cases > 3000);
    CHECK(crossing > 0);  // some spans cross δm or δe: the scalar fallback is exercised
    CHECK(mismatches == 0);
}

TEST_CASE("lanes: a pack's cohort points are the scalar evaluate_cohort_in_phase doubles", "[medium][lanes]") {
    const MediumModel model = build_medium_model(test_material(0.5), test_settings(NormalModel::thornton_ning_capped, 12.0));
    const PairType& pair = model.pairs[0];
    const contact::NormalLaw& law = pair.law.normal;
    const contact::BasicNormalLaw<Lanes> lanes_law{Lanes(law.effective_modulus), Lanes(law.effective_radius),
                                                   Lanes(law.hertz_coefficient), Lanes(law.yield_overlap),
                                                   Lanes(law.yield_force),       Lanes(law.plastic_stiffness),
                                                   Lanes(law.max_plastic_overlap)};
    const contact::BasicUnloadingBranch<Lanes> cap{Lanes(pair.cap_branch.unloading_radius),
                                                   Lanes(pair.cap_branch.plastic_overlap)};
    const contact::BasicTangentialLaw<Lanes> tangential{Lanes(pair.law.tangential.stiffness_per_radius),
                                                        Lanes(pair.law.tangential.friction)};
    const std::size_t n = model.cohorts.size() - model.cohorts.size() % lane_count;
    long mismatches = 0, cases = 0;
    for (const double previous : {1.0, 0.7}) {
        for (std::size_t first = 0; first < n; first += lane_count) {
            auto cohort = [&](std::size_t l) -> const Cohort& { return model.cohorts[first + l]; };
            auto history = [&](std::size_t l) {
                return previous < 1.0 ? evaluate_cohort(pair, cohort(l), {}, previous).normal.history
                                      : contact::NormalHistory{};
            };
            const contact::BasicNormalHistory<Lanes> h{
                lanes_of([&](std::size_t l) { return history(l).max_overlap; }),
                {lanes_of([&](std::size_t l) { return history(l).branch.unloading_radius; }),
                 lanes_of([&](std::size_t l) { return history(l).branch.plastic_overlap; })}};
            const Lanes c = lanes_of([&](std::size_t l) { return cohort(l).orientation_cosine; });
            const Lanes b = lanes_of([&](std::size_t l) { return orientation_sine(cohort(l).orientation_cosine); });
            const Lanes r = lanes_of([&](std::size_t l) { return cohort(l).initial_distance; });
            for (const double stretch : {0.95, 0.8, 0.72, 0.69, 0.6}) {
                const BasicCohortPoint<Lanes> p = detail::cohort_point<false>(
                    lanes_law, cap, tangential, Lanes(pair.contact_distance), r, h,
                    orientation_point(Lanes(stretch), c, b));
                for (std::size_t l = 0; l < lane_count; ++l) {
                    const CohortPoint q = evaluate_cohort_in_phase(pair, cohort(l), history(l), stretch);
                    const bool same = p.overlap[l] == q.overlap && p.branch_length[l] == q.branch_length &&
                                      p.cos_theta[l] == q.cos_theta && p.sin_theta[l] == q.sin_theta &&
                                      p.overlap_rate[l] == q.overlap_rate && p.slip_rate[l] == q.slip_rate &&
                                      p.normal.force[l] == q.normal.force && p.normal.stiffness[l] == q.normal.stiffness &&
                                      p.normal.contact_radius[l] == q.normal.contact_radius &&
                                      contact::regime_in_lane<Lanes>(p.normal.regime, l) == q.normal.regime &&
                                      p.tangential_stiffness[l] == q.tangential_stiffness;
                    mismatches += same ? 0 : 1;
                    ++cases;
                }
            }
        }
    }
    CHECK(cases > 500);
    CHECK(mismatches == 0);
}
