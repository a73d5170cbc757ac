// The event roots of the cohort-wise path: the first point on the event side, within 1e-15 of the
// root, whatever way the bracket is ordered or the Newton steps go.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <utility>

#include "granpress/medium/event_crossing.hpp"

using granpress::medium::first_crossing;
using granpress::medium::first_crossing_newton;

namespace {

// The answer is on the event side, and the root lies between it and a point 1e-15 (relative) back.
void check_answer(double answer, double root, double value_there) {
    CHECK(value_there > 0.0);
    CHECK(std::abs(answer - root) <= 1.5e-15 * std::max(1.0, std::abs(root)));
}

}  // namespace

TEST_CASE("first_crossing_newton: slip onset from first touch, in either bracket order, in fewer evaluations",
          "[medium][root]") {
    // As a stick limit from first touch at a: T and μFn both grow as (x − a)^{3/2}, their difference
    // changes sign once, at the root r; beyond it the cohort slips (g > 0).
    const double r = 0.37;
    auto value = [&](double x) { return std::pow(x, 1.5) * (x - r); };
    auto slope = [&](double x) { return 1.5 * std::sqrt(x) * (x - r) + std::pow(x, 1.5); };
    int newton_evaluations = 0, illinois_evaluations = 0;
    auto g = [&](double x) {
        ++newton_evaluations;
        return std::pair{value(x), slope(x)};
    };
    auto g_plain = [&](double x) {
        ++illinois_evaluations;
        return value(x);
    };
    const double answer = first_crossing_newton(g, 0.0, 1.0, value(1.0), slope(1.0));
    check_answer(answer, r, value(answer));
    const double plain = first_crossing(g_plain, 0.0, 1.0, value(1.0));
    check_answer(plain, r, value(plain));
    CHECK(2 * newton_evaluations < illinois_evaluations);  // measured 8 against 19 (with g(a))

    // The event side at the smaller x (loading: λ falls): the mirror image.
    auto mirror = [&](double x) { return std::pair{value(1.0 - x), -slope(1.0 - x)}; };
    const double mirrored = first_crossing_newton(mirror, 1.0, 0.0, value(1.0), -slope(1.0));
    check_answer(mirrored, 1.0 - r, value(1.0 - mirrored));
}

TEST_CASE("first_crossing_newton: a step that would leave the bracket bisects instead", "[medium][root]") {
    // Unimodal on the bracket (up, then down): at b the slope points away from the root, so Newton
    // from b would leave [a, b]; the one root is at 1/6.
    auto value = [](double x) { return std::sin(std::numbers::pi * x) - 0.5; };
    auto g = [&](double x) { return std::pair{value(x), std::numbers::pi * std::cos(std::numbers::pi * x)}; };
    const double b = 0.7;
    REQUIRE(g(b).second < 0.0);
    const double answer = first_crossing_newton(g, 0.0, b, value(b), g(b).second);
    check_answer(answer, 1.0 / 6.0, value(answer));
}

TEST_CASE("first_crossing_newton: no slope to use (zero or NaN) still finds the root", "[medium][root]") {
    auto value = [](double x) { return x * x - 2.0; };
    for (const double bad : {0.0, std::nan("")}) {
        int calls = 0;
        // The slope is withheld at every point: every step is a bisection, which must still converge.
        auto g = [&](double x) {
            ++calls;
            return std::pair{value(x), bad};
        };
        const double answer = first_crossing_newton(g, 1.0, 2.0, value(2.0), bad);
        check_answer(answer, std::sqrt(2.0), value(answer));
        CHECK(calls < 60);
    }
}
