// Throughput of the shared contact law: normal force alone, and normal + tangential, over a
// mixed population of contacts (elastic, plastic, unloading, capped, separated).
// Report: items_per_second = contact evaluations per second on one core.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "granpress/contact/contact_law.hpp"

using namespace granpress;
using namespace granpress::contact;

namespace {
struct Population {
    std::vector<NormalLaw> laws;
    std::vector<TangentialLaw> tangential;
    std::vector<NormalHistory> histories;
    std::vector<TangentialHistory> springs;
    std::vector<double> overlaps;
    std::vector<Vec3> normals, slips;
};

Population make_population(std::size_t n) {
    Population p;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Material m;
    m.young_modulus = 7.5e9;
    m.poisson_ratio = 0.3;
    m.yield_pressure = 100e6;
    m.true_density = 1560;
    m.max_plastic_indentation_ratio = 0.22;
    m.sliding_friction = 0.5;
    for (std::size_t i = 0; i < n; ++i) {
        const double r1 = 100e-6 + 255e-6 * u(rng), r2 = 100e-6 + 255e-6 * u(rng);
        const auto pair = particle_pair(m, r1, m, r2);
        const auto law = make_normal_law(pair, NormalModel::thornton_ning_capped);
        // Pre-load each contact to a random depth (up to past the cap), then sit at a random
        // fraction of it: every branch of the law is exercised.
        const double depth = law.yield_overlap * std::exp(u(rng) * std::log(2.0 * law.max_plastic_overlap / law.yield_overlap));
        const auto loaded = evaluate_normal(law, depth, {});
        p.laws.push_back(law);
        p.tangential.push_back(make_tangential_law(pair));
        p.histories.push_back(loaded.history);
        p.springs.push_back({});
        p.overlaps.push_back(depth * (0.5 + 0.6 * u(rng)));
        p.normals.push_back({0.0, 0.6, 0.8});
        p.slips.push_back({1e-9 * u(rng), -1e-9 * u(rng), 0.0});
    }
    return p;
}

void normal_force(benchmark::State& state) {
    Population p = make_population(4096);
    for (auto _ : state) {
        double total = 0.0;
        for (std::size_t i = 0; i < p.laws.size(); ++i) {
            const NormalState s = evaluate_normal(p.laws[i], p.overlaps[i], p.histories[i]);
            p.histories[i] = s.history;
            total += s.force;
        }
        benchmark::DoNotOptimize(total);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(p.laws.size()));
}
BENCHMARK(normal_force);

void normal_and_tangential_force(benchmark::State& state) {
    Population p = make_population(4096);
    for (auto _ : state) {
        double total = 0.0;
        for (std::size_t i = 0; i < p.laws.size(); ++i) {
            const NormalState s = evaluate_normal(p.laws[i], p.overlaps[i], p.histories[i]);
            p.histories[i] = s.history;
            const TangentialState t =
                evaluate_tangential(p.tangential[i], p.springs[i], p.normals[i], p.slips[i], s.contact_radius, s.force);
            p.springs[i] = t.history;
            total += s.force + t.force.x;
        }
        benchmark::DoNotOptimize(total);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(p.laws.size()));
}
BENCHMARK(normal_and_tangential_force);
}  // namespace

BENCHMARK_MAIN();
