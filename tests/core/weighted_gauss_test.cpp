// The weighted Gauss rule against exact moments: n nodes integrate w·x^k exactly for k < 2n.
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/core/error.hpp"
#include "granpress/core/weighted_gauss.hpp"

using namespace granpress;

TEST_CASE("weighted Gauss: exact for w x^k, k < 2n, against closed-form moments", "[core][quadrature]") {
    // w = 1/x on [2, 7.1] (granule surface by diameter, uniform by volume): ∫ x^{k−1} = (b^k − a^k)/k, ln(b/a) at k = 0.
    const double a = 2.0, b = 7.1;
    for (int n : {1, 2, 3, 5, 8, 16}) {
        const QuadratureRule rule = weighted_gauss([](double x) { return 1.0 / x; }, a, b, n);
        REQUIRE(rule.nodes.size() == static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
            CHECK(rule.nodes[i] > a);
            CHECK(rule.nodes[i] < b);
            CHECK(rule.weights[i] > 0.0);
            if (i > 0) CHECK(rule.nodes[i] > rule.nodes[i - 1]);
        }
        for (int k = 0; k < 2 * n; ++k) {
            double sum = 0.0;
            for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
            const double exact = k == 0 ? std::log(b / a) : (std::pow(b, k) - std::pow(a, k)) / k;
            INFO("n = " << n << ", k = " << k);
            CHECK(sum == Approx(exact).epsilon(1e-12));
        }
    }
}

TEST_CASE("weighted Gauss–Radau: the last node at b, exact for w x^k, k < 2n − 1", "[core][quadrature]") {
    const double a = 2.0, b = 7.1;
    for (int n : {1, 2, 3, 5, 8}) {
        const QuadratureRule rule = weighted_gauss_radau([](double x) { return 1.0 / x; }, a, b, n);
        REQUIRE(rule.nodes.size() == static_cast<std::size_t>(n));
        CHECK(rule.nodes.back() == b);
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
            CHECK(rule.nodes[i] > a);
            CHECK(rule.weights[i] > 0.0);
            if (i > 0) CHECK(rule.nodes[i] > rule.nodes[i - 1]);
        }
        for (int k = 0; k < 2 * n - 1; ++k) {
            double sum = 0.0;
            for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
            const double exact = k == 0 ? std::log(b / a) : (std::pow(b, k) - std::pow(a, k)) / k;
            INFO("n = " << n << ", k = " << k);
            CHECK(sum == Approx(exact).epsilon(1e-12));
        }
    }
    // w = 1 on [−1, 1], 2 nodes: −1/3 and 1 with weights 3/2 and 1/2 (the classical Radau rule).
    const QuadratureRule two = weighted_gauss_radau([](double) { return 1.0; }, -1.0, 1.0, 2);
    CHECK(two.nodes[0] == Approx(-1.0 / 3.0).epsilon(1e-14));
    CHECK(two.weights[0] == Approx(1.5).epsilon(1e-14));
    CHECK(two.weights[1] == Approx(0.5).epsilon(1e-14));
}

TEST_CASE("weighted Gauss: with w = 1 it is Gauss–Legendre", "[core][quadrature]") {
    // The 2-point rule on [−1, 1]: ±1/√3, weights 1.
    const QuadratureRule rule = weighted_gauss([](double) { return 1.0; }, -1.0, 1.0, 2);
    CHECK(rule.nodes[0] == Approx(-1.0 / std::sqrt(3.0)).epsilon(1e-14));
    CHECK(rule.nodes[1] == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-14));
    CHECK(rule.weights[0] == Approx(1.0).epsilon(1e-14));
    CHECK(rule.weights[1] == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("weighted Gauss: bad counts, intervals and weights are refused", "[core][quadrature]") {
    auto one = [](double) { return 1.0; };
    CHECK_THROWS_AS(weighted_gauss(one, 0.0, 1.0, 0), InputError);
    CHECK_THROWS_AS(weighted_gauss(one, 0.0, 1.0, 65), InputError);
    CHECK_THROWS_AS(weighted_gauss(one, 1.0, 1.0, 2), InputError);
    CHECK_THROWS_AS(weighted_gauss([](double x) { return x - 0.5; }, 0.0, 1.0, 2), InputError);
    CHECK_THROWS_AS(weighted_gauss([](double) { return 0.0; }, 0.0, 1.0, 2), InputError);
    CHECK_THROWS_AS(weighted_gauss([](double) { return std::nan(""); }, 0.0, 1.0, 2), InputError);
}
