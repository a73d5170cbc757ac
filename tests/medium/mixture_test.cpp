// Mixtures (issue 6): the surface rule over all components' classes reduces exactly to the
// single material — a card mixed with itself, or with a second card at zero mass fraction.
#include <catch2/catch.hpp>

#include "granpress/medium/curve.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

namespace {
Curve frictionless_curve(const Formulation& f, const MediumSettings& s) {
    CurveRequest request;
    request.target_pressure = 150e6;
    request.unload = true;
    request.points = 40;
    return run_curve(build_medium_model(f, s), request, IntegratorKind::algebraic);
}

void require_same_curve(const Curve& a, const Curve& b) {
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        CHECK(a.points[i].relative_density == Approx(b.points[i].relative_density).epsilon(1e-12));
        CHECK(a.points[i].axial_pressure == Approx(b.points[i].axial_pressure).epsilon(1e-10).margin(1e-6));
        CHECK(a.points[i].radial_pressure == Approx(b.points[i].radial_pressure).epsilon(1e-10).margin(1e-6));
        CHECK(a.points[i].coordination_number == Approx(b.points[i].coordination_number).epsilon(1e-12));
    }
}

Material polydisperse() {
    Material m = test_material();
    m.size = SizeDistribution{};
    m.size.shape = SizeShape::uniform_by_volume;
    m.size.min_diameter = 200e-6;
    m.size.max_diameter = 710e-6;
    return m;
}
}  // namespace

TEST_CASE("A material mixed with itself gives the single-material curve", "[medium][mixture]") {
    const Material m = polydisperse();
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 10.0);
    s.size_classes = 3;
    const Curve single = frictionless_curve(Formulation::single(m), s);
    for (double w : {0.5, 0.3}) {
        const Formulation self{"self mixture", {{m, w}, {m, 1.0 - w}}};
        require_same_curve(single, frictionless_curve(self, s));
    }
}

TEST_CASE("A second component at zero mass fraction changes nothing", "[medium][mixture]") {
    const Material a = polydisperse();
    Material b = test_material();
    b.young_modulus = 30e9;
    b.yield_pressure = 300e6;
    b.true_density = 2300.0;
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 10.0);
    s.size_classes = 3;
    require_same_curve(frictionless_curve(Formulation::single(a), s), frictionless_curve({"a + b", {{a, 1.0}, {b, 0.0}}}, s));
}

TEST_CASE("Volume fractions and true density of a mixture follow the mass fractions", "[medium][mixture]") {
    Material a = test_material(), b = test_material();
    a.true_density = 1500.0;
    b.true_density = 3000.0;
    const Formulation f{"a + b", {{a, 0.5}, {b, 0.5}}};
    const auto v = f.volume_fractions();
    CHECK(v[0] == Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(v[1] == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(f.true_density() == Approx(2000.0).epsilon(1e-15));
}
