// fit bed round trip: a profile made by the effective medium with known Py and κe, plus 2 %
// noise on the pressure, gives them back.
#include <catch2/catch.hpp>

#include <random>

#include "granpress/analysis/bed_fit.hpp"
#include "granpress/core/error.hpp"

using namespace granpress;
using namespace granpress::analysis;

namespace {
Material bed_material() {
    Material m;
    m.name = "synthetic";
    m.young_modulus = 7.5e9;
    m.poisson_ratio = 0.3;
    m.yield_pressure = 90e6;
    m.true_density = 1560.0;
    m.max_plastic_indentation_ratio = 0.25;
    m.size.shape = SizeShape::monodisperse;
    m.size.diameter = 400e-6;
    return m;
}

BedFitSetup setup_for(const Material& start, std::vector<std::string> free) {
    BedFitSetup s;
    s.start = start;
    s.settings.model = NormalModel::thornton_ning_capped;
    s.settings.closure.initial_coordination = 6.0;
    s.settings.closure.coordination_slope = 10.0;
    s.settings.orientation_nodes = 24;
    s.settings.gap_nodes = 8;
    s.settings.size_classes = 1;
    s.request.points = 600;  // dense output: the fit interpolates D(P) between curve points
    s.integrator = medium::IntegratorKind::algebraic;  // frictionless: the closed form is the forward model
    s.free = std::move(free);
    return s;
}

BedProfile synthetic_profile(const Material& truth, const BedFitSetup& setup, double noise, std::uint64_t seed) {
    const medium::Curve c = bed_curve(truth, setup, 150e6, true);
    BedProfile p;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, noise);
    for (std::size_t i = 0; i < c.points.size(); i += 30) {
        const auto& point = c.points[i];
        if (point.upper_punch_pressure < 2e6) continue;  // the press starts measuring at 2 MPa
        p.relative_density.push_back(point.relative_density);
        p.axial_pressure.push_back(point.upper_punch_pressure * (1.0 + gauss(rng)));
        p.unloading.push_back(point.phase != medium::Phase::load);
    }
    // Noise must not make the loading branch non-monotone: keep pressures increasing there.
    for (std::size_t i = 1; i < p.axial_pressure.size(); ++i)
        if (!p.unloading[i] && p.axial_pressure[i] <= p.axial_pressure[i - 1]) p.axial_pressure[i] = p.axial_pressure[i - 1] * 1.001;
    return p;
}
}  // namespace

TEST_CASE("fit bed recovers Py and kappa_e from a noisy load-unload profile", "[analysis]") {
    const Material truth = bed_material();
    Material start = truth;
    start.yield_pressure = 50e6;
    start.max_plastic_indentation_ratio = 0.18;
    const BedFitSetup setup = setup_for(start, {"yield_pressure", "max_plastic_indentation_ratio"});
    const BedProfile profile = synthetic_profile(truth, setup, 0.02, 7);
    const auto fit = fit_bed(setup, profile);
    REQUIRE(fit.converged);
    // Tolerances (README): Py and κe within 10 % at 2 % pressure noise.
    CHECK(fit.parameters[0].value == Approx(truth.yield_pressure).epsilon(0.10));
    CHECK(fit.parameters[1].value == Approx(truth.max_plastic_indentation_ratio).epsilon(0.10));
    CHECK(fit.parameters[0].lower < truth.yield_pressure * 1.2);
    CHECK(fit.rms_residual < 0.01);
}

TEST_CASE("fit bed: noise-free data give the parameters back exactly", "[analysis]") {
    const Material truth = bed_material();
    Material start = truth;
    start.yield_pressure = 60e6;
    const BedFitSetup setup = setup_for(start, {"yield_pressure"});
    const auto fit = fit_bed(setup, synthetic_profile(truth, setup, 0.0, 1));
    REQUIRE(fit.converged);
    CHECK(fit.parameters[0].value == Approx(truth.yield_pressure).epsilon(1e-4));
}

TEST_CASE("fit bed: bad profiles get a clear message", "[analysis]") {
    BedProfile few{{0.7, 0.8}, {1e7, 2e7}, {false, false}};
    CHECK_THROWS_WITH(check_bed_profile(few, 2), Catch::Contains("at least 5"));
    BedProfile megapascal{{0.70, 0.75, 0.80, 0.85, 0.9}, {10, 20, 40, 80, 150}, std::vector<bool>(5, false)};
    CHECK_THROWS_WITH(check_bed_profile(megapascal, 1), Catch::Contains("in MPa"));
    BedProfile zigzag{{0.70, 0.78, 0.75, 0.85, 0.9}, {1e7, 2e7, 4e7, 8e7, 1.5e8}, std::vector<bool>(5, false)};
    CHECK_THROWS_WITH(check_bed_profile(zigzag, 1), Catch::Contains("non-monotone"));
    BedProfile dense{{0.70, 0.75, 0.80, 0.85, 1.9}, {1e7, 2e7, 4e7, 8e7, 1.5e8}, std::vector<bool>(5, false)};
    CHECK_THROWS_WITH(check_bed_profile(dense, 1), Catch::Contains("outside (0, 1.5)"));
}
