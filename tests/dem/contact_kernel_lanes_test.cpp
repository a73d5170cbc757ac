// The contact laws over lanes (core/lanes.hpp): each lane of evaluate_contact<Lanes> must give the
// doubles of evaluate_contact<double> for that contact, bit for bit, whatever regimes the other lanes
// are in. The DEM pair loop relies on it for results that depend on neither the build's lane width
// nor the thread count.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "../contact/random_materials.hpp"
#include "granpress/contact/contact_law.hpp"
#include "granpress/contact/same_material_pairs.hpp"
#include "granpress/dem/contact_kernel.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

Vec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> gauss;
    const Vec3 v{gauss(rng), gauss(rng), gauss(rng)};
    return v * (1.0 / norm(v));
}

// One contact as the engine meets it: a history left by an earlier load to δm (virgin, elastic,
// plastic or past the cap), a spring and a rolling torque of either sign, and an overlap now that
// loads past δm, unloads, or is apart.
struct RandomContact {
    double radius_a = 0.0, radius_b = 0.0, effective_mass = 0.0;
    ContactHistory history;
    ContactKinematics kinematics;
};

RandomContact random_contact(test::RandomMaterials& random, const contact::ContactLaw& law, double radius_a,
                             double radius_b) {
    std::mt19937_64& rng = random.rng;
    RandomContact c;
    c.radius_a = radius_a;
    c.radius_b = radius_b;
    c.effective_mass = random.log_uniform(1e-9, 1e-5);
    const double scale = std::isfinite(law.normal.yield_overlap) ? law.normal.yield_overlap : 1e-4 * law.normal.effective_radius;
    const double cap = std::isfinite(law.normal.max_plastic_overlap) ? law.normal.max_plastic_overlap : 30.0 * scale;
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    const double max_overlap = kind == 0 ? 0.0
                               : kind == 1 ? scale * random.uniform(0.1, 1.0)
                               : kind == 2 ? random.uniform(scale, cap)
                                           : cap * random.uniform(1.0, 1.5);
    if (max_overlap > 0.0) c.history.normal = contact::evaluate_normal(law.normal, max_overlap, contact::NormalHistory{}).history;
    const double reference = max_overlap > 0.0 ? max_overlap : scale;
    c.kinematics.overlap = reference * random.uniform(-0.3, 1.4);
    c.kinematics.normal = random_unit(rng);
    c.kinematics.approach_speed = random.uniform(-0.1, 0.1);
    c.kinematics.slip_increment = random_unit(rng) * (reference * random.uniform(0.0, 0.3));
    c.kinematics.relative_angular_velocity = random_unit(rng) * random.uniform(0.0, 50.0);
    if (random.uniform(0.0, 1.0) < 0.8) {
        const double fn = contact::evaluate_normal(law.normal, reference, contact::NormalHistory{}).force;
        c.history.tangential.force = random_unit(rng) * (law.tangential.friction * fn * random.uniform(0.0, 1.2));
        c.history.tangential.stiffness = law.tangential.stiffness_per_radius * std::sqrt(law.normal.effective_radius * reference) *
                                         random.uniform(0.5, 1.5);
        c.history.rolling.torque = random_unit(rng) * (law.rolling.friction * law.normal.effective_radius * fn *
                                                       random.uniform(0.0, 1.2));
    }
    return c;
}

}  // namespace

TEST_CASE("each lane of evaluate_contact<Lanes> gives the scalar call's doubles, in every regime and model",
          "[dem][lanes]") {
    test::RandomMaterials random;
    constexpr std::size_t W = lane_count;
    constexpr std::array<NormalModel, 3> models{NormalModel::hertz, NormalModel::thornton_ning,
                                                NormalModel::thornton_ning_capped};
    std::array<long, 5> regimes{};
    long sliding = 0, compared = 0;
    for (int trial = 0; trial < 600; ++trial) {
        Material m = random.material();
        if (trial % 4 == 0) m.rolling_friction = 0.0;
        m.rolling = trial % 2 ? RollingModel::constant_torque : RollingModel::spring_limited;
        const NormalModel model = models[static_cast<std::size_t>(trial) % models.size()];
        const double damping = (trial / 3) % 2 ? 0.3 : 0.0, dt = 1e-7;
        const contact::SameMaterialPairs pairs(m);
        std::array<RandomContact, W> contacts;
        for (auto& c : contacts) {
            const double ra = random.radius(), rb = random.radius();
            c = random_contact(random, contact::make_contact_law(pairs(ra, rb), model, m.rolling), ra, rb);
        }
        auto each = [&](auto field) { return gather<Lanes>([&](std::size_t l) { return field(contacts[l]); }); };
        auto each_vec3 = [&](auto field) { return gather_vec3<Lanes>([&](std::size_t l) { return field(contacts[l]); }); };
        const auto law = contact::make_contact_law(pairs(each([](auto& c) { return c.radius_a; }),
                                                         each([](auto& c) { return c.radius_b; })),
                                                   model, m.rolling);
        BasicContactHistory<Lanes> history;
        history.normal.max_overlap = each([](auto& c) { return c.history.normal.max_overlap; });
        history.normal.branch = {each([](auto& c) { return c.history.normal.branch.unloading_radius; }),
                                 each([](auto& c) { return c.history.normal.branch.plastic_overlap; })};
        history.tangential = {each_vec3([](auto& c) { return c.history.tangential.force; }),
                              each([](auto& c) { return c.history.tangential.stiffness; })};
        history.rolling.torque = each_vec3([](auto& c) { return c.history.rolling.torque; });
        BasicContactKinematics<Lanes> kin;
        kin.normal = each_vec3([](auto& c) { return c.kinematics.normal; });
        kin.overlap = each([](auto& c) { return c.kinematics.overlap; });
        kin.approach_speed = each([](auto& c) { return c.kinematics.approach_speed; });
        kin.slip_increment = each_vec3([](auto& c) { return c.kinematics.slip_increment; });
        kin.relative_angular_velocity = each_vec3([](auto& c) { return c.kinematics.relative_angular_velocity; });
        const BasicContactOutcome<Lanes> out =
            evaluate_contact(law, history, kin, each([](auto& c) { return c.effective_mass; }), damping, dt);
        for (std::size_t l = 0; l < W; ++l) {
            RandomContact& c = contacts[l];
            const contact::ContactLaw one = contact::make_contact_law(pairs(c.radius_a, c.radius_b), model, m.rolling);
            ContactHistory h = c.history;
            const ContactOutcome expected = evaluate_contact(one, h, c.kinematics, c.effective_mass, damping, dt);
            INFO("trial " << trial << ", lane " << l << ", regime " << contact::regime_name(expected.regime));
            CHECK(contact::regime_in_lane<Lanes>(out.regime, l) == expected.regime);
            CHECK(same_bits(lane(out.normal_force, l), expected.normal_force));
            CHECK(same_bits(lane(out.tangential_force, l), expected.tangential_force));
            CHECK(same_bits(lane(out.rolling_torque, l), expected.rolling_torque));
            CHECK(same_bits(lane(out.bound_stiffness, l), expected.bound_stiffness));
            CHECK(lane(out.sliding, l) == expected.sliding);
            CHECK(same_bits(lane(history.normal.max_overlap, l), h.normal.max_overlap));
            CHECK(same_bits(lane(history.normal.branch.unloading_radius, l), h.normal.branch.unloading_radius));
            CHECK(same_bits(lane(history.normal.branch.plastic_overlap, l), h.normal.branch.plastic_overlap));
            CHECK(same_bits(lane(history.tangential.force, l), h.tangential.force));
            CHECK(same_bits(lane(history.tangential.stiffness, l), h.tangential.stiffness));
            CHECK(same_bits(lane(history.rolling.torque, l), h.rolling.torque));
            ++regimes[static_cast<std::size_t>(expected.regime)];
            sliding += expected.sliding;
            ++compared;
        }
    }
    // The random contacts reach every regime, and some slide: no branch of the laws went untested.
    for (long seen : regimes) CHECK(seen > compared / 50);
    CHECK(sliding > compared / 50);
}
