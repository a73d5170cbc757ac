// Heckel and Kawakita fits recover the parameters of synthetic curves (DESIGN 1.8).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "granpress/analysis/compaction_summary.hpp"

using namespace granpress::analysis;

TEST_CASE("Heckel fit recovers K and A of an exact Heckel curve, on the stated window", "[analysis]") {
    const double k = 1.0 / 85e6, a = 0.62;
    std::vector<double> p, d;
    for (int i = 0; i <= 100; ++i) {
        p.push_back(2e6 * i);
        d.push_back(1.0 - std::exp(-(k * p.back() + a)));  // ln(1/(1−D)) = K P + A
    }
    const auto fit = heckel_fit(p, d);
    REQUIRE(fit);
    CHECK(fit->yield_pressure == Approx(85e6).epsilon(1e-10));
    CHECK(fit->intercept == Approx(a).epsilon(1e-10));
    CHECK(fit->min_pressure >= 0.2 * 200e6);
    CHECK(fit->max_pressure <= 0.8 * 200e6);
    CHECK(fit->points > 50);
}

TEST_CASE("Heckel fit ignores points at D >= 1", "[analysis]") {
    std::vector<double> p{1e6, 2e6, 3e6, 4e6, 5e6, 6e6}, d{0.7, 0.75, 0.8, 0.85, 1.01, 1.05};
    const auto fit = heckel_fit(p, d, 0.0, 1.0);
    REQUIRE(fit);
    CHECK(fit->max_pressure == 4e6);
}

TEST_CASE("Kawakita fit recovers a and b, linear form and nonlinear check agree", "[analysis]") {
    const double a = 0.41, b = 1.0 / 12e6, d0 = 0.5;
    std::vector<double> p, d;
    for (int i = 0; i <= 60; ++i) {
        p.push_back(3e6 * i);
        const double c = a * b * p.back() / (1.0 + b * p.back());
        d.push_back(d0 / (1.0 - c));  // C = 1 − D0/D
    }
    const auto fit = kawakita_fit(p, d, d0);
    REQUIRE(fit);
    CHECK(fit->a == Approx(a).epsilon(1e-10));
    CHECK(fit->b == Approx(b).epsilon(1e-10));
    CHECK(fit->nonlinear_a == Approx(a).epsilon(1e-9));
    CHECK(fit->nonlinear_b == Approx(b).epsilon(1e-9));
    CHECK(fit->max_relative_difference() < 1e-9);
}

TEST_CASE("Kawakita nonlinear fit differs from the linear form on noisy data, both near the truth", "[analysis]") {
    const double a = 0.4, b = 1.0 / 20e6, d0 = 0.55;
    std::vector<double> p, d;
    for (int i = 1; i <= 40; ++i) {
        p.push_back(5e6 * i);
        const double c = a * b * p.back() / (1.0 + b * p.back()) * (1.0 + 0.002 * ((i % 3) - 1));
        d.push_back(d0 / (1.0 - c));
    }
    const auto fit = kawakita_fit(p, d, d0);
    REQUIRE(fit);
    CHECK(fit->nonlinear_a == Approx(a).epsilon(0.02));
    CHECK(fit->nonlinear_b == Approx(b).epsilon(0.1));
    CHECK(fit->max_relative_difference() > 0.0);
}

TEST_CASE("curve interpolation and elastic recovery", "[analysis]") {
    std::vector<double> d{0.6, 0.7, 0.8}, p{0.0, 10e6, 30e6};
    CHECK(*pressure_at_density(d, p, 0.75) == Approx(20e6));
    CHECK(*density_at_pressure(p, d, 20e6) == Approx(0.75));
    CHECK_FALSE(pressure_at_density(d, p, 0.9));
    CHECK(elastic_recovery(0.6, 0.63) == Approx(0.05));
}

TEST_CASE("density at a pressure on a branch that is not monotone: the first crossing", "[analysis]") {
    // Rearrangement drops the pressure of a DEM branch: 5 MPa is crossed first between 0.55 and 0.60.
    const std::vector<double> d{0.50, 0.55, 0.60, 0.65, 0.70}, p{0.0, 2e6, 8e6, 3e6, 20e6};
    CHECK(*density_at_first_pressure(p, d, 5e6) == Approx(0.575));
    CHECK(*density_at_first_pressure(p, d, 14e6) == Approx(0.65 + 0.05 * 11.0 / 17.0));
    CHECK_FALSE(density_at_first_pressure(p, d, 25e6));
}
