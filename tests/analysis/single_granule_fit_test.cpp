// Round trip: platen data made with known E and Py plus 2 % noise are recovered by the fit.
#include <catch2/catch.hpp>

#include <random>

#include "granpress/analysis/single_granule_fit.hpp"
#include "granpress/core/error.hpp"

using namespace granpress;
using namespace granpress::analysis;

namespace {
Material granule() {
    Material m;
    m.young_modulus = 6e9;
    m.poisson_ratio = 0.3;
    m.yield_pressure = 80e6;
    m.true_density = 1560;
    m.max_plastic_indentation_ratio = 0.22;
    return m;
}

PlatenTest synthetic_test(const Material& m, double radius, double noise, std::uint64_t seed) {
    PlatenTest t;
    const double peak = 0.06 * radius;
    for (int i = 0; i <= 60; ++i) t.displacement.push_back(peak * i / 60.0);
    for (int i = 1; i <= 30; ++i) t.displacement.push_back(peak * (1.0 - 0.01 * i));  // unloading branch
    t.force = platen_force(m, radius, NormalModel::thornton_ning_capped, t.displacement);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, noise);
    for (double& f : t.force) f = std::max(0.0, f * (1.0 + gauss(rng)));
    return t;
}
}  // namespace

TEST_CASE("fit single-granule recovers E and Py from noisy load-unload data", "[analysis]") {
    const Material truth = granule();
    const double radius = 250e-6;
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        const PlatenTest test = synthetic_test(truth, radius, 0.02, seed);
        Material start = truth;
        start.young_modulus = 15e9;  // far from the truth
        start.yield_pressure = 30e6;
        const auto fit = fit_single_granule(start, radius, NormalModel::thornton_ning_capped, test);
        REQUIRE(fit.converged);
        const auto& e = fit.parameters[0];
        const auto& py = fit.parameters[1];
        // Tolerances stated in README: Py within 3 %, E within 10 % for 2 % noise on 90 points.
        CHECK(py.value == Approx(truth.yield_pressure).epsilon(0.03));
        CHECK(e.value == Approx(truth.young_modulus).epsilon(0.10));
        CHECK(py.lower < py.value);
        CHECK(py.upper > py.value);
        CHECK(fit.rms_residual < 0.03);
    }
}

TEST_CASE("Noise-free platen data give back the exact parameters", "[analysis]") {
    const Material truth = granule();
    const PlatenTest test = synthetic_test(truth, 250e-6, 0.0, 1);
    Material start = truth;
    start.young_modulus = 3e9;
    start.yield_pressure = 150e6;
    const auto fit = fit_single_granule(start, 250e-6, NormalModel::thornton_ning_capped, test);
    REQUIRE(fit.converged);
    CHECK(fit.parameters[0].value == Approx(truth.young_modulus).epsilon(1e-5));
    CHECK(fit.parameters[1].value == Approx(truth.yield_pressure).epsilon(1e-6));
}

TEST_CASE("Bad platen data get a clear message", "[analysis]") {
    const Material m = granule();
    PlatenTest few{{0, 1e-6, 2e-6}, {0, 1e-3, 2e-3}};
    REQUIRE_THROWS_WITH(fit_single_granule(m, 250e-6, NormalModel::thornton_ning, few), Catch::Contains("at least 5"));
    PlatenTest micrometres = synthetic_test(m, 250e-6, 0.0, 1);
    for (double& u : micrometres.displacement) u *= 1e6;  // µm written as m
    REQUIRE_THROWS_WITH(fit_single_granule(m, 250e-6, NormalModel::thornton_ning, micrometres),
                        Catch::Contains("um rather than m"));
    PlatenTest zigzag = synthetic_test(m, 250e-6, 0.0, 1);
    std::swap(zigzag.displacement[10], zigzag.displacement[20]);
    REQUIRE_THROWS_WITH(fit_single_granule(m, 250e-6, NormalModel::thornton_ning, zigzag), Catch::Contains("monotone"));
}
