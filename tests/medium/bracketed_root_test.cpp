// The bracketed root of the medium's solvers (phase-end guesses, the cohort-wise stop).
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/core/error.hpp"
#include "granpress/medium/bracketed_root.hpp"

using granpress::NumericalError;
using granpress::medium::bracketed_root;

TEST_CASE("bracketed_root: exact roots to ~2e-15 in either bracket order, and few evaluations", "[medium][root]") {
    int evaluations = 0;
    // A steep, convex stand-in for the loading pressure: P = (1 − λ)^{3/2} e^{20(1 − λ)}, target 1.
    auto loading = [&](double l) {
        ++evaluations;
        return std::pow(1.0 - l, 1.5) * std::exp(20.0 * (1.0 - l)) - 1.0;
    };
    const double root = bracketed_root(loading, 0.5, 1.0, loading(0.5), loading(1.0));
    CHECK(evaluations <= 14);  // 12, with the two at the ends
    CHECK(std::abs(loading(root)) < 1e-13);  // |dP/dλ| ≈ 30 at the root: |Δλ| ≲ 3e-15
    CHECK(bracketed_root(loading, 1.0, 0.5, loading(1.0), loading(0.5)) == Approx(root).epsilon(4e-15));

    // √2 exactly, on a polynomial.
    auto square = [](double x) { return x * x - 2.0; };
    CHECK(bracketed_root(square, 1.0, 2.0, -1.0, 2.0) == Approx(std::sqrt(2.0)).epsilon(4e-15));
    // A root at an end is returned as it is.
    CHECK(bracketed_root(square, std::sqrt(2.0), 2.0, 0.0, 2.0) == std::sqrt(2.0));
}

TEST_CASE("bracketed_root: no sign change (or NaN) on the bracket is a NumericalError", "[medium][root]") {
    auto f = [](double x) { return x * x + 1.0; };
    CHECK_THROWS_AS(bracketed_root(f, -1.0, 1.0, 2.0, 2.0), NumericalError);
    CHECK_THROWS_AS(bracketed_root(f, -1.0, 1.0, std::nan(""), 2.0), NumericalError);
}

TEST_CASE("bracketed_root: a guess on the far side of the root, and the root refined from it", "[medium][root]") {
    using granpress::medium::BracketEnd;
    using granpress::medium::guess_and_root;
    using granpress::medium::root_bracket;
    auto square = [](double x) { return x * x - 2.0; };
    const double root = std::sqrt(2.0);
    // The ends of the 24-bit bracket on the side of a = 1 (f < 0) and of b = 2: either side of √2, within 2^-23.
    const auto [below, above] = root_bracket(square, 1.0, 2.0, -1.0, 2.0, 24);
    CHECK(below <= root);
    CHECK(above >= root);
    CHECK(above - below < 2.0 * root * std::ldexp(1.0, -23));
    CHECK(above - below > 0.0);  // a bracket, not the root: 24 bits stop early
    // From the reversed bracket the sides follow a and b.
    const auto [at_a, at_b] = root_bracket(square, 2.0, 1.0, 2.0, -1.0, 24);
    CHECK(at_a == above);
    CHECK(at_b == below);
    // guess_and_root: that guess, and the 52-bit root.
    for (const auto& [a, b] : {std::pair{1.0, 2.0}, std::pair{2.0, 1.0}}) {
        INFO("bracket [" << a << ", " << b << "]");
        const auto [guess, refined] = guess_and_root(square, a, b, square(a), square(b), 24, BracketEnd::side_of_b);
        CHECK(guess == (b > a ? above : below));
        CHECK(refined == Approx(root).epsilon(4e-15));
    }
}
