// One full load–unload curve of the effective medium (to 200 MPa and back to 1e-4 of the peak),
// per solver and resolution: the median time per curve and curves per second (issue 3: target
// <= 1 ms per curve). Material: the MCC card; "frictionless" sets μs = μw = 0 (algebraic oracle).
#include <benchmark/benchmark.h>

#include "granpress/io/material_card.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/medium_model.hpp"

namespace {

using namespace granpress;
using namespace granpress::medium;

struct Case {
    bool friction;
    int size_classes;
    double slope;
    IntegratorKind kind;
};

void curve(benchmark::State& state, Case c) {
    Material m = io::load_material_card(GRANPRESS_SOURCE_DIR "/models/materials/mcc-granules.toml").material;
    if (!c.friction) m.sliding_friction = m.wall_friction = 0.0;
    // Defaults: automatic orientation nodes (20; 40 for one size) × 8 gap nodes, linear closure, Z0 = 6.
    MediumSettings s;
    s.size_classes = c.size_classes;
    s.closure.coordination_slope = c.slope;
    const MediumModel model = build_medium_model(m, s);
    CurveRequest r;
    r.target_pressure = 200e6;
    r.unload = true;
    r.points = 100;
    for (auto _ : state) {
        Curve out = run_curve(model, r, c.kind);
        benchmark::DoNotOptimize(out.points.data());
    }
    state.counters["cohorts"] = static_cast<double>(model.cohorts.size());
    state.counters["curves_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                             benchmark::Counter::kIsRate);
}

}  // namespace

// Frictionless, closed form (the oracle): monodisperse at d32, and the cards' 3 classes with births.
BENCHMARK_CAPTURE(curve, algebraic_frictionless_mono_k0, Case{false, 1, 0.0, IntegratorKind::algebraic})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, algebraic_frictionless_3classes_k12, Case{false, 3, 12.0, IntegratorKind::algebraic})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
// Frictionless through the integrators (punch work integrated, stop events located).
BENCHMARK_CAPTURE(curve, cvode_frictionless_mono_k0, Case{false, 1, 0.0, IntegratorKind::cvode})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, cohortwise_frictionless_mono_k0, Case{false, 1, 0.0, IntegratorKind::cohortwise})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
// With friction (μs = 0.5, μw = 0.2): tangential forces integrated, stick/slip events.
BENCHMARK_CAPTURE(curve, cvode_friction_mono_k0, Case{true, 1, 0.0, IntegratorKind::cvode})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, odeint_friction_mono_k0, Case{true, 1, 0.0, IntegratorKind::odeint})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
// Cohort-wise: closed-form stick/slip per cohort, events as roots, the bed summed on the nodes.
BENCHMARK_CAPTURE(curve, cohortwise_friction_mono_k0, Case{true, 1, 0.0, IntegratorKind::cohortwise})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, cohortwise_friction_3classes_k0, Case{true, 3, 0.0, IntegratorKind::cohortwise})
    ->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, cvode_friction_3classes_k0, Case{true, 3, 0.0, IntegratorKind::cvode})
    ->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
// The scenario cards' full resolution with friction (1620 cohorts: 9 size pair types × 20 × (1 + 8)).
BENCHMARK_CAPTURE(curve, cvode_friction_3classes_k12, Case{true, 3, 12.0, IntegratorKind::cvode})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, odeint_friction_3classes_k12, Case{true, 3, 12.0, IntegratorKind::odeint})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, cohortwise_friction_3classes_k12, Case{true, 3, 12.0, IntegratorKind::cohortwise})
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(curve, cohortwise_frictionless_3classes_k12, Case{false, 3, 12.0, IntegratorKind::cohortwise})
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
