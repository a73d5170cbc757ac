// The normal laws against the exact results of DESIGN 1.2–1.3, over many seeded random
// materials, radii and loading depths.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "granpress/contact/contact_law.hpp"
#include "granpress/contact/overlap_path.hpp"
#include "random_materials.hpp"

using namespace granpress;
using namespace granpress::contact;
using Catch::Matchers::WithinRel;

namespace {
constexpr int cases = 500;

NormalState load_to(const NormalLaw& law, double overlap) { return evaluate_normal(law, overlap, NormalHistory{}); }

// Work done loading from zero to δm on the uncapped law: Hertz part plus the plastic trapezoid.
double loading_work(const NormalLaw& law, double max_overlap) {
    const double dy = law.yield_overlap, plastic = max_overlap - dy;
    return 0.4 * law.yield_force * dy + law.yield_force * plastic + 0.5 * law.plastic_stiffness * plastic * plastic;
}
}  // namespace

TEST_CASE("Hertz law: F = (4/3) E* sqrt(R*) delta^(3/2), stiffness 2 E* a, no dissipation", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < cases; ++i) {
        const Material m = random.material();
        const double r = random.radius();
        const auto pair = particle_pair(m, r, m, r);
        const auto law = make_normal_law(pair, NormalModel::hertz);
        const double overlap = random.log_uniform(1e-6, 0.1) * r;
        const auto s = load_to(law, overlap);
        const double expected = (4.0 / 3.0) * pair.effective_modulus * std::sqrt(pair.effective_radius) * std::pow(overlap, 1.5);
        REQUIRE_THAT(s.force, WithinRel(expected, 1e-13));
        REQUIRE_THAT(s.stiffness, WithinRel(2.0 * pair.effective_modulus * std::sqrt(pair.effective_radius * overlap), 1e-13));
        REQUIRE(s.regime == Regime::elastic);
        const auto loop = walk_overlap_path(law, {0.0, overlap, 0.0}, 4000);
        REQUIRE(std::abs(path_work(loop)) < 1e-12 * expected * overlap);
    }
}

TEST_CASE("Thornton-Ning identities of DESIGN 1.2 hold for random materials and depths", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < cases; ++i) {
        const Material m = random.material();
        const double r1 = random.radius(), r2 = random.radius();
        const auto pair = particle_pair(m, r1, m, r2);
        const auto law = make_normal_law(pair, NormalModel::thornton_ning);
        const double x = random.log_uniform(1.0001, 2000.0);
        const double dm = x * law.yield_overlap;
        const auto loaded = load_to(law, dm);
        const double Fy = law.yield_force;
        REQUIRE(loaded.regime == Regime::plastic);
        REQUIRE_THAT(loaded.force, WithinRel(Fy * (3.0 * x - 1.0) / 2.0, 1e-12));  // Fm
        // Rp = (Fe/Fm) R* by the seed's definition (eq. 5), and its closed form.
        const double Fe = law.hertz_coefficient * dm * std::sqrt(dm);
        const auto& branch = loaded.history.branch;
        REQUIRE_THAT(branch.unloading_radius, WithinRel(Fe / loaded.force * pair.effective_radius, 1e-12));
        REQUIRE_THAT(branch.unloading_radius,
                     WithinRel(pair.effective_radius * 2.0 * std::pow(x, 1.5) / (3.0 * x - 1.0), 1e-12));
        // δp from the condition that the unloading curve passes through (δm, Fm), seed eq. 4.
        const double dp_seed = dm - std::cbrt(std::pow(3.0 * loaded.force / (4.0 * pair.effective_modulus *
                                                                             std::sqrt(branch.unloading_radius)), 2.0));
        REQUIRE_THAT(dm - branch.plastic_overlap, WithinRel(dm - dp_seed, 1e-9));
        REQUIRE_THAT(dm - branch.plastic_overlap, WithinRel(law.yield_overlap * (3.0 * x - 1.0) / (2.0 * std::sqrt(x)), 1e-12));
        // Unloading starts at Fm with the Hertz stiffness 2E*√(R*δm).
        const auto at_peak = evaluate_normal(law, dm, loaded.history);
        REQUIRE(at_peak.regime == Regime::unloading);
        REQUIRE_THAT(at_peak.force, WithinRel(loaded.force, 1e-12));
        REQUIRE_THAT(at_peak.stiffness, WithinRel(2.0 * pair.effective_modulus * std::sqrt(pair.effective_radius * dm), 1e-12));
    }
}

TEST_CASE("The force is continuous at the yield overlap and at the cap, the slope jumps by sqrt(de/dy) at the cap",
          "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < cases; ++i) {
        const Material m = random.material();
        const double r = random.radius();
        const auto pair = particle_flat_wall(m, r);
        const auto law = make_normal_law(pair, NormalModel::thornton_ning_capped);
        if (!(law.max_plastic_overlap > 1.01 * law.yield_overlap)) continue;
        const double eps = 1e-9;
        const double dy = law.yield_overlap, de = law.max_plastic_overlap;
        // Each side extrapolated to the kink along its own slope must meet the other: a jump in
        // the force would remain, while the slopes (stiff past the cap) are accounted for exactly.
        auto meet = [&](double kink, const auto& below, const auto& above) {
            const double from_below = below.force + below.stiffness * eps * kink;
            const double from_above = above.force - above.stiffness * eps * kink;
            REQUIRE_THAT(from_above, WithinRel(from_below, 1e-10));
        };
        meet(dy, load_to(law, dy * (1 - eps)), load_to(law, dy * (1 + eps)));
        const auto below = load_to(law, de * (1 - eps)), above = load_to(law, de * (1 + eps));
        REQUIRE(below.regime == Regime::plastic);
        REQUIRE(above.regime == Regime::capped);
        meet(de, below, above);
        REQUIRE_THAT(above.stiffness / below.stiffness, WithinRel(std::sqrt(de / dy), 1e-6));
        REQUIRE_THAT(above.stiffness, WithinRel(2.0 * pair.effective_modulus * std::sqrt(pair.effective_radius * de), 1e-6));
    }
}

TEST_CASE("Reloading below the maximum overlap retraces unloading and rejoins the plastic line", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < cases; ++i) {
        const Material m = random.material();
        const double r = random.radius();
        const auto law = make_normal_law(particle_pair(m, r, m, r), NormalModel::thornton_ning);
        const double dm = random.log_uniform(2.0, 500.0) * law.yield_overlap;
        const auto loaded = load_to(law, dm);
        const double dp = loaded.history.branch.plastic_overlap;
        const double mid = dp + random.uniform(0.05, 0.95) * (dm - dp);
        // Unload to just above δp, reload to mid: same force as on the way down.
        const auto down = evaluate_normal(law, mid, loaded.history);
        const auto bottom = evaluate_normal(law, dp + 1e-3 * (dm - dp), down.history);
        const auto up = evaluate_normal(law, mid, bottom.history);
        REQUIRE(down.regime == Regime::unloading);
        REQUIRE(up.force == down.force);
        REQUIRE(up.history.max_overlap == dm);
        // Past δm the contact is plastic again, on the same line as virgin loading.
        const double beyond = dm * random.uniform(1.01, 2.0);
        const auto past = evaluate_normal(law, beyond, up.history);
        REQUIRE(past.regime == Regime::plastic);
        REQUIRE_THAT(past.force, WithinRel(law.yield_force + law.plastic_stiffness * (beyond - law.yield_overlap), 1e-12));
        // Below δp the surfaces are apart: no force, history kept until g_hist.
        const auto apart = evaluate_normal(law, 0.5 * dp, past.history);
        REQUIRE(apart.force == 0.0);
        REQUIRE(apart.regime == Regime::separated);
        REQUIRE(apart.history.max_overlap == past.history.max_overlap);
        const double gap = 0.05 * law.effective_radius;
        const double touching = past.history.branch.plastic_overlap;
        REQUIRE_FALSE(history_expired(law, past.history, touching - 0.99 * gap, gap));
        REQUIRE(history_expired(law, past.history, touching - 1.01 * gap, gap));
    }
}

TEST_CASE("The energy dissipated in a load-unload loop equals the analytical loop area", "[contact]") {
    test::RandomMaterials random;
    for (int i = 0; i < 100; ++i) {
        const Material m = random.material();
        const double r = random.radius();
        const auto pair = particle_pair(m, r, m, r);
        const double x = random.log_uniform(1.5, 300.0);
        {
            const auto law = make_normal_law(pair, NormalModel::thornton_ning);
            const double dm = x * law.yield_overlap;
            const auto loaded = load_to(law, dm);
            const auto& b = loaded.history.branch;
            // Recovered elastic work (2/5) Fm (δm − δp) (DESIGN 1.2).
            const double analytic = loading_work(law, dm) - 0.4 * loaded.force * (dm - b.plastic_overlap);
            // Waypoints at the kinks (δy, and δp where the force reaches zero) keep the trapezoid
            // rule's error O(h²) on every segment.
            const auto loop = walk_overlap_path(law, {0.0, law.yield_overlap, dm, b.plastic_overlap, 0.0}, 20000);
            REQUIRE_THAT(path_work(loop), WithinRel(analytic, 2e-6));
        }
        {
            // Capped law loaded past δe: only the loop up to δe dissipates; the capped branch is elastic.
            const auto law = make_normal_law(pair, NormalModel::thornton_ning_capped);
            const double de = law.max_plastic_overlap;
            if (!(de > 1.5 * law.yield_overlap) || 1.5 * de >= r) continue;
            const double Fm_e = load_to(law, de).force;
            const double analytic = loading_work(law, de) - 0.4 * Fm_e * (de - cap_branch(law).plastic_overlap);
            const auto loop = walk_overlap_path(law, {0.0, law.yield_overlap, de, 1.5 * de, cap_branch(law).plastic_overlap, 0.0},
                                          20000);
            REQUIRE_THAT(path_work(loop), WithinRel(analytic, 2e-6));
        }
    }
}

TEST_CASE("A cap at the yield overlap is plain Hertz, no cap is the original law", "[contact]") {
    test::RandomMaterials random;
    Material m = random.material();
    const double r = 200e-6;
    auto pair = particle_pair(m, r, m, r);
    const auto original = make_normal_law(pair, NormalModel::thornton_ning);
    pair.max_plastic_overlap = original.yield_overlap;
    const auto capped_at_yield = make_normal_law(pair, NormalModel::thornton_ning_capped);
    const auto hertz = make_normal_law(pair, NormalModel::hertz);
    for (double k : {1.5, 10.0, 100.0}) {
        const double d = k * original.yield_overlap;
        REQUIRE_THAT(load_to(capped_at_yield, d).force, WithinRel(load_to(hertz, d).force, 1e-12));
    }
    pair.max_plastic_overlap = 1e9;
    const auto far_cap = make_normal_law(pair, NormalModel::thornton_ning_capped);
    REQUIRE(load_to(far_cap, 50 * original.yield_overlap).force == load_to(original, 50 * original.yield_overlap).force);
}

TEST_CASE("normal_force_of, evaluate_normal with a kept cap branch and with the history given give evaluate_normal's "
          "doubles on every branch",
          "[contact]") {
    // Random load-unload-reload paths through elastic, plastic, unloading and capped points: the
    // force from the returned history and regime is the force evaluate_normal returned, and the
    // medium's overloads (cap_branch made once; the history given, not updated) return the same
    // force, and the same history or the one they were given; they are separated exactly below δp.
    test::RandomMaterials random;
    long points = 0;
    std::array<long, 5> seen{};
    for (int c = 0; c < 100; ++c) {
        const Material m = random.material();
        const double r1 = random.radius(), r2 = random.radius();
        for (NormalModel model : {NormalModel::hertz, NormalModel::thornton_ning, NormalModel::thornton_ning_capped}) {
            const NormalLaw law = make_normal_law(particle_pair(m, r1, m, r2), model);
            const double scale = model == NormalModel::hertz ? 1e-3 * std::min(r1, r2) : law.yield_overlap;
            const double deep = std::isfinite(law.max_plastic_overlap) ? 2.0 * law.max_plastic_overlap : 40.0 * scale;
            std::vector<double> waypoints{0.0};
            for (int k = 0; k < 6; ++k) waypoints.push_back(random.uniform(-0.2, 1.0) * deep);
            NormalHistory h;
            const UnloadingBranch cap = cap_branch(law);
            auto visit = [&](double overlap) {
                const NormalState s = evaluate_normal(law, overlap, h);
                const NormalState kept = evaluate_normal(law, cap, overlap, h);
                REQUIRE(kept.force == s.force);
                REQUIRE(kept.regime == s.regime);
                REQUIRE(kept.history.max_overlap == s.history.max_overlap);
                REQUIRE(kept.history.branch.unloading_radius == s.history.branch.unloading_radius);
                REQUIRE(kept.history.branch.plastic_overlap == s.history.branch.plastic_overlap);
                const NormalState given = evaluate_normal_given_history(law, cap, overlap, h);
                REQUIRE(given.force == s.force);
                REQUIRE(given.stiffness == s.stiffness);
                REQUIRE(given.contact_radius == s.contact_radius);
                REQUIRE(given.regime == s.regime);
                REQUIRE(given.history.max_overlap == h.max_overlap);
                REQUIRE(given.history.branch.unloading_radius == h.branch.unloading_radius);
                REQUIRE(given.history.branch.plastic_overlap == h.branch.plastic_overlap);
                // Separated exactly when δ ≤ δp of the history (0 if it never yielded): the test the
                // medium's sweeps make without the law (algebraic_curve.cpp, CohortPaths::in_contact).
                REQUIRE((given.regime == Regime::separated) == (overlap <= touching_overlap(law, h)));
                h = s.history;
                REQUIRE(normal_force_of(law, overlap, s.history, s.regime) == s.force);
                ++seen[static_cast<std::size_t>(s.regime)];
                ++points;
            };
            for (std::size_t w = 1; w < waypoints.size(); ++w)
                for (int k = 1; k <= 200; ++k) visit(waypoints[w - 1] + (waypoints[w] - waypoints[w - 1]) * k / 200);
        }
    }
    CHECK(points == 100 * 3 * 6 * 200);
    for (long n : seen) CHECK(n > 100);  // every regime was visited
}
