// Screening throughput (issue 6): N formulations around the MCC card (E, Py, κe, size varied),
// screened on T threads exactly as `granpress screen` does. Not a Google Benchmark loop: one
// timed pass, because the figure asked for is the wall time of a 10,000-row screen.
//   bench_screen [rows=10000] [threads=2] [integrator=algebraic|cvode|odeint|cohortwise] [friction=0|1]
// With friction=0 the card is made frictionless (the algebraic closed form applies).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "granpress/analysis/screening.hpp"
#include "granpress/core/parallel_map.hpp"
#include "granpress/io/material_card.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/medium/medium_model.hpp"

using namespace granpress;

int main(int argc, char** argv) {
    const std::size_t rows = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
    const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
    const std::string integrator = argc > 3 ? argv[3] : "algebraic";
    const bool friction = argc > 4 && std::atoi(argv[4]) != 0;
    const std::string root = GRANPRESS_SOURCE_DIR;
    Material base = io::load_material_card(root + "/models/materials/mcc-granules.toml").material;
    if (!friction) base.sliding_friction = base.wall_friction = 0.0;
    const io::ScenarioCard scenario = io::load_scenario_card(root + "/models/scenarios/die-small.toml");
    analysis::ScreenSetup setup;
    if (scenario.medium) io::read_medium_card(*scenario.medium, setup.settings);
    setup.request.target_pressure = 200e6;
    setup.request.unload = true;
    setup.request.points = 60;
    setup.integrator = integrator == "cvode"        ? medium::IntegratorKind::cvode
                       : integrator == "odeint"     ? medium::IntegratorKind::odeint
                       : integrator == "cohortwise" ? medium::IntegratorKind::cohortwise
                                                    : medium::IntegratorKind::algebraic;
    setup.die = scenario.die;
    setup.fill = scenario.fill;
    setup.target_pressures = {50e6, 100e6, 150e6};
    setup.target_densities = {0.75, 0.85};

    std::vector<Formulation> formulations;
    for (std::size_t i = 0; i < rows; ++i) {
        Material m = base;
        m.young_modulus = 5e9 + 5e9 * static_cast<double>(i % 10) / 9.0;
        m.yield_pressure = 50e6 + 100e6 * static_cast<double>((i / 10) % 10) / 9.0;
        m.max_plastic_indentation_ratio = 0.15 + 0.15 * static_cast<double>((i / 100) % 10) / 9.0;
        m.size = SizeDistribution{};
        m.size.diameter = 250e-6 + 350e-6 * static_cast<double>((i / 1000) % 10) / 9.0;
        formulations.push_back(Formulation::single(m));
    }
    std::vector<analysis::ScreenOutcome> results(rows);
    const auto start = std::chrono::steady_clock::now();
    parallel_for_each_index(
        rows, threads, [&](std::size_t i) { results[i] = analysis::screen_formulation(formulations[i], setup); },
        [](std::size_t) {}, [] { return false; });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::size_t failed = 0;
    for (const auto& r : results) failed += r.status != "ok";
    // The node counts the screen's models used (orientation: automatic unless the card sets it).
    const medium::MediumSettings resolved = medium::build_medium_model(formulations.front(), setup.settings).settings;
    std::printf("screened %zu formulations (%s, %s, monodisperse, %d orientation x (1 + %d) gap nodes) on %d "
                "thread(s): %.3f s, %.1f formulations/s, %.3f ms each per thread; %zu failed\n",
                rows, integrator.c_str(), friction ? "with friction" : "frictionless",
                resolved.orientation_nodes, resolved.gap_nodes, threads, seconds,
                static_cast<double>(rows) / seconds, 1e3 * seconds * threads / static_cast<double>(rows), failed);
    if (failed) std::printf("first failure: %s\n", [&] {
        for (const auto& r : results) if (r.status != "ok") return r.status.c_str();
        return "";
    }());
    return 0;
}
