// DEM throughput on the reference bed (issue 4): ≈ 5,000 MCC granules of 200–710 µm in a 10 mm
// die, Hertz + Mindlin (elastic, the LAMMPS comparison case of DESIGN 4), oedometric compression by
// the upper punch. Counters: particle-steps/s and contact evaluations/s, for 1 and 2 threads,
// and heap bytes per particle. When LAMMPS (Debian package `lammps`) is on the PATH, the same
// bed is written as a data file and run with `pair_style granular` for the same number of steps.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "granpress/core/heap_reuse.hpp"
#include "granpress/dem/filling.hpp"
#include "granpress/dem/renumbering.hpp"
#include "granpress/dem/simulation.hpp"
#include "granpress/dem/time_step.hpp"
#include "granpress/io/material_card.hpp"
#include "granpress/io/packing.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

constexpr double die_radius = 5e-3;
constexpr long granules = 5000;
constexpr double scaling = 1e4;
double granpress_one_thread_rate = 0.0;  // particle-steps/s, for the ratio to LAMMPS

const Material& material() {
    static const Material m = [] {
        Material m = io::load_material_card(GRANPRESS_SOURCE_DIR "/models/materials/mcc-granules.toml").material;
        m.rolling_friction = 0.0;  // Hertz + Mindlin only, as the LAMMPS case
        return m;
    }();
    return m;
}

EngineSettings settings_for(const Particles& p) {
    double r_min = 1.0;
    for (double r : p.radius) r_min = std::min(r_min, r);
    EngineSettings es;
    es.time_step = 0.05 * rayleigh_time(material(), r_min, scaling);
    es.density_scaling = scaling;
    es.gravity = {};
    es.skin = 0.2 * r_min;
    es.normal_model = NormalModel::hertz;
    es.damping_ratio = 0.0;
    return es;
}

// A dense bed: random insertion, then pressed by the punch (with damping) to D ≥ 0.62 and 1 MPa.
const Simulation& reference_bed() {
    static const std::unique_ptr<Simulation> bed = [] {
        std::mt19937_64 rng(1);
        Particles p = insert_spheres(material(), die_radius, granules, scaling * material().true_density, 0.2, rng);
        EngineSettings es = settings_for(p);
        const double measuring_step = es.time_step;
        es.time_step *= 0.4;  // the jamming impacts of the preparation need a smaller step
        es.damping_ratio = 0.3;
        DieWalls walls;
        walls.die_radius = die_radius;
        double top = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z + p.radius[i]);
        walls.upper_z = top;
        walls.upper_velocity = -0.5;
        auto sim = std::make_unique<Simulation>(material(), es, walls, std::move(p));
        const double solid = sim->particles().solid_volume();
        auto density = [&] { return solid / (sim->walls().area() * sim->walls().height()); };
        while (density() < 0.62 || sim->wall_force(Wall::upper_punch) / sim->walls().area() < 1e6) sim->step();
        sim->walls().upper_velocity = 0.0;
        for (int k = 0; k < 2000; ++k) sim->step();  // let the bed ring down a little
        sim->walls().upper_velocity = -0.01;  // slow oedometric compression while measuring
        sim->settings().damping_ratio = 0.0;
        sim->settings().time_step = measuring_step;
        // Numbered anew in the formed bed's own slabs, as a die run does after its fill.
        return std::make_unique<Simulation>(material(), renumbered_by_slabs(sim->state()));
    }();
    return *bed;
}

void BM_dem_reference_bed(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    omp_set_num_threads(threads);
    Simulation sim = reference_bed();
    const long evaluations0 = sim.contact_evaluations(), rebuilds0 = sim.rebuild_count();
    long steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : state) {
        sim.step();
        ++steps;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (threads == 1 && elapsed > 0.0)
        granpress_one_thread_rate = static_cast<double>(sim.particles().size()) * static_cast<double>(steps) / elapsed;
    const double n = static_cast<double>(sim.particles().size());
    state.counters["particle_steps_per_s"] = benchmark::Counter(n * static_cast<double>(steps), benchmark::Counter::kIsRate);
    state.counters["contact_evals_per_s"] =
        benchmark::Counter(static_cast<double>(sim.contact_evaluations() - evaluations0), benchmark::Counter::kIsRate);
    state.counters["bytes_per_particle"] = static_cast<double>(sim.memory_bytes()) / n;
    state.counters["particles"] = n;
    state.counters["pairs_per_particle"] = static_cast<double>(sim.pairs().size()) / n;
    state.counters["steps_per_rebuild"] = static_cast<double>(steps) / std::max(1L, sim.rebuild_count() - rebuilds0);
}
BENCHMARK(BM_dem_reference_bed)->Arg(1)->Arg(2)->UseRealTime()->MinTime(3.0)->Unit(benchmark::kMicrosecond);

// One neighbour rebuild of the reference bed (the search, then the merge into the contact store,
// both split between the threads, and the wall lists, serial), which the step does every
// `steps_per_rebuild` steps; 1 and 2 threads.
void BM_dem_neighbour_rebuild(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    omp_set_num_threads(threads);
    Simulation sim = reference_bed();
    for (auto _ : state) sim.rebuild_neighbours();
    state.counters["pairs"] = static_cast<double>(sim.pairs().size());
}
BENCHMARK(BM_dem_neighbour_rebuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

// How long one cache line takes to go from one thread's core to the other's and back, ns: what a
// line written by one thread and read by the other costs the engine (the pairs and particles at the
// threads' cut). On this host it changes for seconds to minutes at a time, and the parallel
// efficiency with it: 90-160 ns with efficiencies of 0.95, 350-456 ns with 0.70 (0.80-0.84 since the
// slabs run across the bed's smallest section, 7cd832f: fewer pairs across the cut). 0 without two
// threads on two CPUs.
double core_round_trip_ns() {
    if (omp_get_num_procs() < 2) return 0.0;  // the two threads would spin on one CPU
    alignas(64) std::atomic<long> flag{0};
    constexpr long trips = 20000;
    double seconds = 0.0;
    bool pair_of_threads = false;
#pragma omp parallel num_threads(2)
    {
        // The runtime may give fewer threads (OMP_THREAD_LIMIT, OMP_DYNAMIC): then no partner to wait for.
#pragma omp single
        pair_of_threads = omp_get_num_threads() == 2;
        if (!pair_of_threads) {
        } else if (omp_get_thread_num() == 1) {
            for (long k = 0; k < trips; ++k) {
                while (flag.load(std::memory_order_acquire) != 2 * k + 1) {
                }
                flag.store(2 * k + 2, std::memory_order_release);
            }
        } else {
            const auto t0 = std::chrono::steady_clock::now();
            for (long k = 0; k < trips; ++k) {
                flag.store(2 * k + 1, std::memory_order_release);
                while (flag.load(std::memory_order_acquire) != 2 * k + 2) {
                }
            }
            seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
    }
    return 1e9 * seconds / trips;
}

// Parallel efficiency, rate(2 threads) / (2 rate(1 thread)), from rounds of 1 thread then 2 threads
// on the same bed, a fraction of a second each. On this host two threads run at 0.64-0.97 of twice
// one thread's rate, in spells of seconds to minutes (as the core-to-core round trip changes: see
// core_round_trip_ns), so the two 3-second runs above can fall in different spells; a round's two
// halves share one. Reports the median round and the spread, and the median core-to-core round trip
// measured at the start of each round.
void BM_dem_parallel_efficiency(benchmark::State& state) {
    const long steps = state.range(0);
    std::vector<double> efficiency, round_trip;
    for (auto _ : state) {
        round_trip.push_back(core_round_trip_ns());
        double rate[2] = {};
        for (const int threads : {1, 2}) {
            omp_set_num_threads(threads);
            Simulation sim = reference_bed();
            for (int k = 0; k < 20; ++k) sim.step();  // the split between the threads settles
            const auto t0 = std::chrono::steady_clock::now();
            for (long k = 0; k < steps; ++k) sim.step();
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            rate[threads - 1] = static_cast<double>(sim.particles().size() * steps) / elapsed;
        }
        efficiency.push_back(rate[1] / (2.0 * rate[0]));
    }
    std::sort(efficiency.begin(), efficiency.end());
    state.counters["efficiency_median"] = efficiency[efficiency.size() / 2];
    state.counters["efficiency_min"] = efficiency.front();
    state.counters["efficiency_max"] = efficiency.back();
    std::sort(round_trip.begin(), round_trip.end());
    state.counters["core_round_trip_ns"] = round_trip[round_trip.size() / 2];  // median
}
BENCHMARK(BM_dem_parallel_efficiency)->Arg(200)->Iterations(15)->Unit(benchmark::kMillisecond);

// The same bed in LAMMPS, if installed: Hertz (hertz/material) + Mindlin, same step and steps.
void BM_lammps_reference_bed(benchmark::State& state) {
    const char* lmp = nullptr;
    for (const char* name : {"lmp", "lmp_serial", "lmp_stable"}) {
        if (std::system(fmt::format("command -v {} > /dev/null 2>&1", name).c_str()) == 0) {
            lmp = name;
            break;
        }
    }
    if (!lmp) {
        state.SkipWithError("LAMMPS not installed (Debian package 'lammps'): no peer comparison");
        for (auto _ : state) {
        }
        return;
    }
    const Simulation& bed = reference_bed();
    const auto dir = std::filesystem::temp_directory_path() / "granpress-bench-lammps";
    std::filesystem::create_directories(dir);
    std::vector<SphereSpec> spheres;
    double top = 0.0;
    for (std::size_t i = 0; i < bed.particles().size(); ++i) {
        spheres.push_back({bed.particles().position[i], bed.particles().radius[i]});
        top = std::max(top, bed.particles().position[i].z + bed.particles().radius[i]);
    }
    io::write_lammps_data((dir / "bed.data").string(), spheres, die_radius * 1.01, top * 1.01,
                          scaling * material().true_density, "granpress bench reference bed");
    const Material& m = material();
    const long steps = static_cast<long>(state.range(0));
    std::ofstream(dir / "in.bench") << fmt::format(
        "units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\nread_data bed.data\n"
        "pair_style granular\npair_coeff * * hertz/material {E} 0.0 {nu} tangential mindlin NULL 0.0 {mu} \n"
        "neighbor {skin} bin\nneigh_modify delay 0 every 1 check yes\n"
        "fix 1 all nve/sphere\n"
        "fix wall all wall/gran granular hertz/material {E} 0.0 {nu} tangential mindlin NULL 0.0 {wmu} "
        "zcylinder {rd}\n"
        "fix lo all wall/gran granular hertz/material {E} 0.0 {nu} tangential mindlin NULL 0.0 {wmu} zplane 0.0 {top}\n"
        "timestep {dt}\nthermo 0\nrun {steps}\n",
        fmt::arg("E", m.young_modulus), fmt::arg("nu", m.poisson_ratio), fmt::arg("mu", m.sliding_friction),
        fmt::arg("wmu", m.wall_friction), fmt::arg("skin", bed.settings().skin), fmt::arg("rd", die_radius),
        fmt::arg("top", top), fmt::arg("dt", bed.settings().time_step), fmt::arg("steps", steps));
    double last_seconds = 0.0, process_seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const int rc = std::system(fmt::format("cd {} && OMP_NUM_THREADS=1 {} -in in.bench -log log.bench -screen none",
                                               dir.string(), lmp).c_str());
        process_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (rc != 0) {
            state.SkipWithError("LAMMPS run failed");
            break;
        }
        // LAMMPS's own "Loop time of T on 1 procs for N steps": the time stepping alone, as granpress's
        // figure is (start-up and reading the data file are 0.1-0.3 s of a 2 s run).
        double seconds = process_seconds;
        std::ifstream log(dir / "log.bench");
        for (std::string line; std::getline(log, line);)
            if (line.rfind("Loop time of ", 0) == 0) seconds = std::stod(line.substr(13));
        state.SetIterationTime(seconds);
        last_seconds = seconds;
    }
    state.counters["particle_steps_per_s"] =
        benchmark::Counter(static_cast<double>(spheres.size() * steps), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["process_seconds"] = process_seconds;
    // Throughput ratio granpress (1 thread) / LAMMPS (1 process), from the last LAMMPS iteration.
    if (last_seconds > 0.0 && granpress_one_thread_rate > 0.0)
        state.counters["granpress_over_lammps"] =
            granpress_one_thread_rate / (static_cast<double>(spheres.size() * steps) / last_seconds);
}
BENCHMARK(BM_lammps_reference_bed)->Arg(2000)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

// As the granpress program runs (cli/main.cpp): the rebuilds' freed blocks stay in the process.
int main(int argc, char** argv) {
    granpress::reuse_freed_heap();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
