// Mindlin–Deresiewicz / Di Renzo–Di Maio tangential spring (DESIGN 1.4): Coulomb cap, rotation
// into the tangent plane, and no energy created by a closed stick cycle while kt falls.
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/contact/contact_law.hpp"
#include "random_materials.hpp"

using namespace granpress;
using namespace granpress::contact;
using Catch::Matchers::WithinRel;

namespace {
Vec3 random_unit(test::RandomMaterials& random) {
    for (;;) {
        const Vec3 v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
        const double n = norm(v);
        if (n > 0.1 && n < 1.0) return v * (1.0 / n);
    }
}
}  // namespace

TEST_CASE("In stick at constant normal load the spring is -kt times the tangential displacement", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < 200; ++i) {
        const Material m = random.material();
        const double r = random.radius();
        const auto pair = particle_pair(m, r, m, r);
        const auto law = make_tangential_law(pair);
        const double a = 0.05 * r;
        const double kt = tangential_stiffness(law, a);
        REQUIRE_THAT(kt, WithinRel((16.0 / 3.0) * pair.effective_shear_modulus * a, 1e-14));
        const Vec3 n{0, 0, 1};
        const Vec3 step{1e-9, -2e-9, 0};
        TangentialHistory h;
        Vec3 total;
        const double huge_normal_force = 1e9;  // no slip
        for (int k = 0; k < 10; ++k) {
            const auto s = evaluate_tangential(law, h, n, step, a, huge_normal_force);
            REQUIRE_FALSE(s.sliding);
            h = s.history;
            total += step;
        }
        REQUIRE_THAT(h.force.x, WithinRel(-kt * total.x, 1e-12));
        REQUIRE_THAT(h.force.y, WithinRel(-kt * total.y, 1e-12));
    }
}

TEST_CASE("The Coulomb cap holds for random histories, normals and increments", "[contact]") {
    test::RandomMaterials random;
    const Material m = random.material();
    const auto law = make_tangential_law(particle_pair(m, 2e-4, m, 3e-4));
    TangentialHistory h;
    int slips = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 n = random_unit(random);
        const Vec3 step = random_unit(random) * random.log_uniform(1e-10, 1e-6);
        const double a = random.uniform(0.0, 2e-5), fn = random.uniform(0.0, 1.0);
        const auto s = evaluate_tangential(law, h, n, step, a, fn);
        REQUIRE(norm(s.force) <= law.friction * fn * (1.0 + 1e-12));
        REQUIRE(std::abs(dot(s.force, n)) <= 1e-9 * (norm(s.force) + 1e-300));
        slips += s.sliding;
        h = s.history;
    }
    REQUIRE(slips > 100);  // the random walk does reach the cap
}

TEST_CASE("Rotating the normal turns the stored spring into the new tangent plane with its magnitude", "[contact]") {
    test::RandomMaterials random;
    const Material m = random.material();
    const auto law = make_tangential_law(particle_pair(m, 2e-4, m, 2e-4));
    for (int i = 0; i < 1000; ++i) {
        const Vec3 n0 = random_unit(random);
        Vec3 t = random_unit(random);
        t -= dot(t, n0) * n0;
        t *= 1.0 / norm(t);
        const double a = 1e-5;
        TangentialHistory h{t * 1e-3, tangential_stiffness(law, a)};
        // A small rigid rotation of the contact about a random axis.
        const Vec3 n1 = n0 + cross(random_unit(random), n0) * 0.01;
        const Vec3 n = n1 * (1.0 / norm(n1));
        const auto s = evaluate_tangential(law, h, n, Vec3{}, a, 1e3);
        REQUIRE_THAT(norm(s.force), WithinRel(1e-3, 1e-12));
        REQUIRE(std::abs(dot(s.force, n)) < 1e-15);
    }
}

namespace {
// Work done on the spring by whatever imposes the displacement, over the cycle:
// load normally (a grows), shear out, unload normally (a falls), shear back, unload.
double closed_stick_cycle_work(bool scale_when_stiffness_falls) {
    Material m;
    m.young_modulus = 5e9;
    m.poisson_ratio = 0.3;
    m.sliding_friction = 1e6;  // stick throughout
    const auto law = make_tangential_law(particle_pair(m, 2e-4, m, 2e-4));
    const Vec3 n{0, 0, 1};
    const int steps = 1000;
    const double shear = 1e-6;
    TangentialHistory h;
    double work = 0.0;
    auto step = [&](double a, double dx) {
        TangentialHistory in = h;
        if (!scale_when_stiffness_falls) in.stiffness = 0.0;  // the naive spring never rescales
        const auto s = evaluate_tangential(law, in, n, {dx, 0, 0}, a, 1e9);
        work += -0.5 * (h.force.x + s.force.x) * dx;  // the agent pushes against the spring
        h = s.history;
    };
    step(2e-5, 0.0);
    for (int k = 0; k < steps; ++k) step(2e-5, shear / steps);
    for (int k = 1; k <= steps; ++k) step(2e-5 * (1.0 - 0.5 * k / steps), 0.0);
    for (int k = 0; k < steps; ++k) step(1e-5, -shear / steps);
    return work;
}
}  // namespace

TEST_CASE("A closed stick cycle with falling kt creates no energy (and would without the rescaling)", "[contact]") {
    const double with_rescaling = closed_stick_cycle_work(true);
    const double naive = closed_stick_cycle_work(false);
    // kt halves between shearing out and back: the rescaled spring dissipates half its energy,
    // the naive one hands back more than it stored.
    REQUIRE(with_rescaling >= 0.0);
    REQUIRE(naive < 0.0);
}

TEST_CASE("Rolling resistance is bounded by mu_r R* Fn and opposes the relative rotation", "[contact]") {
    test::RandomMaterials random;
    const Material m = random.material();
    const auto pair = particle_pair(m, 2e-4, m, 3e-4);
    const auto spring = make_rolling_law(pair, RollingModel::spring_limited);
    const auto constant = make_rolling_law(pair, RollingModel::constant_torque);
    RollingHistory h;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 n = random_unit(random);
        const Vec3 omega = random_unit(random) * random.uniform(0.0, 10.0);
        const double dt = 1e-6, fn = random.uniform(0.0, 1.0), kn = random.uniform(1e3, 1e6);
        const auto s = evaluate_rolling(spring, h, n, omega, omega * dt, kn, fn);
        const double limit = pair.rolling_friction * pair.effective_radius * fn;
        REQUIRE(norm(s.torque) <= limit * (1.0 + 1e-12));
        h = s.history;
        const auto c = evaluate_rolling(constant, {}, n, omega, omega * dt, kn, fn);
        const Vec3 rolling = omega - dot(omega, n) * n;
        if (norm(rolling) > 1e-9 && limit > 0.0) {
            REQUIRE_THAT(norm(c.torque), WithinRel(limit, 1e-12));
            REQUIRE(dot(c.torque, rolling) < 0.0);
        }
    }
}
