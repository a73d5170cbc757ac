// The protocol driver (DESIGN 1.6): phases load → unload → reload, each integrated in λ from
// breakpoint to breakpoint; events (slip onset, re-stick, stop) by the integrator's root finding; a
// restart of the integrator at every mode switch.
// Three paths with the same physics and the same mode decisions (CompactionProblem's): the whole bed
// as one system (integrate_phase); with friction by default cohort by cohort through the same
// integrators (decoupled_phase) — the cohorts are independent under strain control, so one restart
// per event costs one cohort instead of the whole bed, and the stop is located by the whole bed on
// the one output interval that brackets it; and cohort-wise in closed form (cohortwise_phase.cpp,
// IntegratorKind::cohortwise), no integrator at all.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "granpress/material/process.hpp"
#include "granpress/medium/cohortwise_phase.hpp"
#include "granpress/medium/compaction_problem.hpp"
#include "granpress/medium/cvode_integrator.hpp"
#include "granpress/medium/odeint_integrator.hpp"
#include "granpress/medium/phase_grid.hpp"

namespace granpress::medium {
namespace {

struct Target {
    double stretch;
    bool output;
    bool breakpoint;
};

// Merges output points and breakpoints in the direction of motion, ending at `limit`.
std::vector<Target> targets(double from, double limit, double direction, const std::vector<double>& breakpoints,
                            double grid_end, int points) {
    std::vector<Target> out;
    const int n = std::max(points, 2);
    for (int i = 1; i < n; ++i) {
        const double l = from + (grid_end - from) * i / (n - 1);
        if (direction < 0.0 ? l > limit : l < limit) out.push_back({l, true, false});
    }
    for (double b : breakpoints) out.push_back({b, false, true});
    out.push_back({limit, true, true});
    std::sort(out.begin(), out.end(), [direction](const Target& a, const Target& b) {
        return direction < 0.0 ? a.stretch > b.stretch : a.stretch < b.stretch;
    });
    // Coincident targets become one.
    std::vector<Target> merged;
    for (const Target& t : out) {
        if (!merged.empty() && std::abs(merged.back().stretch - t.stretch) < 1e-13) {
            merged.back().output = merged.back().output || t.output;
            merged.back().breakpoint = merged.back().breakpoint || t.breakpoint;
        } else {
            merged.push_back(t);
        }
    }
    return merged;
}

PhaseEnd integrate_phase(CompactionProblem& problem, Integrator& integrator, Curve& curve, std::vector<double>& y,
                         std::vector<int>& flags, Phase phase, double from, double limit, double grid_end,
                         double stop_pressure, int points, bool begin = true) {
    problem.set_stop_pressure(stop_pressure);
    if (begin) problem.begin_phase(phase, from, y.data());
    integrator.start(problem, from, y.data());
    if (curve.points.empty()) curve.points.push_back(problem.point(from, y.data()));
    const auto list = targets(from, limit, problem.direction(), problem.breakpoints(from, limit), grid_end, points);
    double here = from;
    int events_here = 0;
    for (const Target& t : list) {
        for (;;) {
            const AdvanceResult r = integrator.advance(t.stretch, y.data());
            if (!r.root) break;
            integrator.root_flags(flags.data());
            ++curve.stats.events;
            // Events piling up at (almost) one stretch: the modes do not settle.
            events_here = std::abs(r.stretch - here) < 1e-9 ? events_here + 1 : 0;
            here = r.stretch;
            if (events_here > 4 * problem.size() + 16) {
                std::string which;
                for (std::size_t i = 0; i < flags.size(); ++i)
                    if (flags[i]) which += fmt::format(" {}", i == 0 ? std::string("stop") : fmt::format("cohort {} g{}", (i - 1) / 2, (i - 1) % 2));
                throw NumericalError(fmt::format("event chattering at stretch {:.15g}: the stick/slip modes do not "
                                                 "settle (phase {}; events:{})", here, phase_name(phase), which));
            }
            if (flags[0]) {  // the stop condition: target pressure, or the unloading threshold
                curve.points.push_back(problem.point(r.stretch, y.data()));
                return {r.stretch, true};
            }
            problem.apply_events(flags.data(), r.stretch, y.data());
            integrator.start(problem, r.stretch, y.data());
        }
        here = t.stretch;
        if (t.breakpoint) {
            ++curve.stats.breakpoints;
            if (problem.update_modes(t.stretch, y.data())) integrator.start(problem, t.stretch, y.data());
        }
        if (t.output) curve.points.push_back(problem.point(t.stretch, y.data()));
    }
    return {limit, false};
}


// One cohort as its own one-equation system: under strain control the cohorts are independent,
// only the stop condition couples them (DESIGN 1.6). `full` is a full-length state vector of
// which only entry 1 + k is used.
class CohortSystem final : public OdeSystem {
public:
    CohortSystem(CompactionProblem& problem, std::size_t cohort, std::vector<double>& full)
        : problem_(problem), k_(cohort), full_(full) {}
    int size() const override { return 1; }
    int root_count() const override { return 2; }
    void rhs(double stretch, const double* y, double* ydot) override {
        full_[1 + k_] = y[0];
        problem_.cohort_rhs(k_, stretch, full_.data(), ydot);
    }
    void roots(double stretch, const double* y, double* g) override {
        full_[1 + k_] = y[0];
        problem_.cohort_roots(k_, stretch, full_.data(), g);
    }
    void absolute_tolerances(double* atol) const override { atol[0] = problem_.tangential_tolerance(k_); }
    void root_directions(int* d) const override { problem_.cohort_directions(k_, d); }

private:
    CompactionProblem& problem_;
    std::size_t k_;
    std::vector<double>& full_;
};

double problem_cosine(const CompactionProblem& problem, std::size_t k) { return problem.orientation_cosine(k); }

// A phase cohort by cohort (pass A: each cohort integrated alone across the scan nodes, its
// events and cap stops its own), then the bed assembled at the nodes (pass B) and the stop
// located by the global problem on the one node interval that brackets it. Same physics, same
// events, same integrators as integrate_phase; the cost grows as cohorts × (steps + events)
// instead of cohorts × events × cohorts.
PhaseEnd decoupled_phase(CompactionProblem& problem, Integrator& cohort_integrator, Integrator& global,
                         Curve& curve, std::vector<double>& y, std::vector<int>& flags, Phase phase, double from,
                         double limit, double grid_end, double stop_pressure, int points) {
    problem.set_stop_pressure(0.0);
    problem.begin_phase(phase, from, y.data());
    if (curve.points.empty()) curve.points.push_back(problem.point(from, y.data()));
    const double direction = problem.direction();
    const std::vector<double> nodes = scan_nodes(from, limit, grid_end, points, direction);
    const std::size_t cohorts = problem.cohort_count(), count = nodes.size();
    require_memory(static_cast<double>(count) * static_cast<double>(cohorts) * (sizeof(double) + sizeof(TangentialMode)),
                   fmt::format("the cohort-by-cohort pass ({} cohorts x {} scan nodes)", cohorts, count),
                   "reduce the node counts or --points");
    std::vector<double> values(count * cohorts, 0.0);
    std::vector<TangentialMode> modes(count * cohorts);
    const std::vector<TangentialMode> start_modes = problem.modes();
    std::vector<double> full = y, bps;
    std::vector<int> flags2(2, 0);

    for (std::size_t k = 0; k < cohorts; ++k) {  // pass A
        CohortSystem system(problem, k, full);
        double yk = y[1 + k];
        full[1 + k] = yk;
        bps.clear();
        problem.cohort_breakpoints(k, from, limit, bps);
        if (direction < 0.0) std::sort(bps.begin(), bps.end(), std::greater<>());
        else std::sort(bps.begin(), bps.end());
        cohort_integrator.forget_step_size();
        cohort_integrator.start(system, from, &yk);
        std::size_t next_bp = 0;
        double here = from;
        int events_here = 0;
        for (std::size_t i = 0; i < count; ++i) {
            for (;;) {
                const bool bp_first = next_bp < bps.size() && (direction < 0.0 ? bps[next_bp] > nodes[i] : bps[next_bp] < nodes[i]);
                const double target = bp_first ? bps[next_bp] : nodes[i];
                AdvanceResult r;
                try {
                    // Output nodes are interpolated; the stop is the next breakpoint (or the limit).
                    const double stop = next_bp < bps.size() ? bps[next_bp] : limit;
                    r = cohort_integrator.advance_output(target, stop, &yk);
                } catch (const NumericalError& e) {
                    throw NumericalError(fmt::format("{} (cohort {} of {}, cos θ0 = {:.4f}, phase {})", e.what(), k, cohorts,
                                                     problem_cosine(problem, k), phase_name(phase)));
                }
                full[1 + k] = yk;
                if (r.root) {
                    cohort_integrator.root_flags(flags2.data());
                    ++curve.stats.events;
                    events_here = std::abs(r.stretch - here) < 1e-9 ? events_here + 1 : 0;
                    here = r.stretch;
                    if (events_here > 32)
                        throw NumericalError(fmt::format("event chattering at stretch {:.15g} (cohort {}, phase {})",
                                                         here, k, phase_name(phase)));
                    problem.apply_event(k, flags2[0], flags2[1], r.stretch, full.data());
                    yk = full[1 + k];
                    cohort_integrator.start(system, r.stretch, &yk);
                    continue;
                }
                if (!bp_first) break;
                ++next_bp;
                ++curve.stats.breakpoints;
                if (problem.update_mode(k, target, full.data())) {
                    yk = full[1 + k];
                    cohort_integrator.start(system, target, &yk);
                }
            }
            values[i * cohorts + k] = yk;
            modes[i * cohorts + k] = problem.modes()[k];
        }
    }

    // Pass B: the bed at the nodes; the first node past the stop brackets it.
    std::vector<TangentialMode> node_modes(cohorts);
    auto load_node = [&](std::size_t i) {
        for (std::size_t k = 0; k < cohorts; ++k) {
            full[1 + k] = values[i * cohorts + k];
            node_modes[k] = modes[i * cohorts + k];
        }
        problem.set_modes(node_modes);
    };
    // Pass A left every cohort in its mode at the phase end: the phase start needs its own.
    problem.set_modes(start_modes);
    double previous_stretch = from, previous_pressure = problem.upper_pressure(from, y.data());
    std::vector<double> previous_y = y;
    std::vector<TangentialMode> previous_modes = start_modes;
    for (std::size_t i = 0; i < count; ++i) {
        load_node(i);
        const double pressure = problem.upper_pressure(nodes[i], full.data());
        full[0] = previous_y[0] - 0.5 * (pressure + previous_pressure) * (nodes[i] - previous_stretch);  // trapezoid
        const bool crossed = stop_pressure > 0.0 && (direction < 0.0 ? pressure >= stop_pressure : pressure <= stop_pressure);
        if (crossed) {
            // The global problem from the last node before the stop: exact stop, exact work.
            problem.set_modes(previous_modes);
            y = previous_y;
            const PhaseEnd end = integrate_phase(problem, global, curve, y, flags, phase, previous_stretch, nodes[i],
                                                 nodes[i], stop_pressure, 2, false);
            return {end.stretch, true};
        }
        if (output_node(i, count, points)) curve.points.push_back(problem.point(nodes[i], full.data()));
        previous_stretch = nodes[i];
        previous_pressure = pressure;
        previous_y = full;
        previous_modes = node_modes;
    }
    y = previous_y;
    problem.set_modes(previous_modes);
    return {limit, false};
}
}  // namespace

static void warn_full_density(Curve& curve) {
    double highest = 0.0;
    for (const CurvePoint& p : curve.points) highest = std::max(highest, p.relative_density);
    if (highest >= 1.0)
        curve.warnings.push_back(fmt::format("the relative density reached {:.4f} >= 1: the affine model counts "
                                             "overlap volume twice there (DESIGN 1.6)", highest));
}

static Curve integrate_curve(const MediumModel& model, const CurveRequest& request, IntegratorKind kind) {
    if (!request.target_pressure && !request.target_density)
        throw InputError("give a target pressure or a target density for loading");
    auto make = [&]() -> std::unique_ptr<Integrator> {
        if (kind == IntegratorKind::cvode) return std::make_unique<CvodeIntegrator>(request.relative_tolerance);
        return std::make_unique<OdeintIntegrator>(request.relative_tolerance);
    };
    const bool cohortwise = kind == IntegratorKind::cohortwise;
    std::unique_ptr<Integrator> integrator, cohort_integrator;
    if (!cohortwise) integrator = make(), cohort_integrator = make();

    Curve curve;
    curve.stats.name = integrator_name(kind);
    CompactionProblem problem(model, request.die);
    std::vector<double> y(static_cast<std::size_t>(problem.size()), 0.0);
    std::vector<int> flags(static_cast<std::size_t>(problem.root_count()), 0);
    std::unique_ptr<CohortPaths> paths;
    if (cohortwise) paths = std::make_unique<CohortPaths>(model, problem);
    const bool decoupled = !cohortwise && request.cohort_by_cohort && problem.frictional();
    auto phase_run = [&](Phase phase, double from, double limit, double grid_end, double stop) {
        if (cohortwise)
            return cohortwise_phase(problem, *paths, request.die, curve, y, phase, from, limit, grid_end, stop,
                                    request.points);
        if (decoupled)
            return decoupled_phase(problem, *cohort_integrator, *integrator, curve, y, flags, phase, from, limit,
                                   grid_end, stop, request.points);
        return integrate_phase(problem, *integrator, curve, y, flags, phase, from, limit, grid_end, stop, request.points);
    };
    const double floor = model.settings.initial_density / max_modelled_density;
    const double density_limit = request.target_density ? model.settings.initial_density / *request.target_density : floor;

    // Output grid ends from the frictionless closed form (friction only makes the bed stiffer).
    // (If the frictionless bed cannot reach the target, friction may: let the integrator decide.)
    double peak_guess = density_limit;
    try {
        peak_guess = loading_end_guess(model, request, request.die);
    } catch (const InputError&) {
        if (request.target_density) throw;
    }
    const PhaseEnd load = phase_run(Phase::load, 1.0, density_limit, peak_guess, request.target_pressure.value_or(0.0));
    if (!load.stopped && !request.target_density)
        throw InputError(fmt::format("target pressure {:.4g} MPa cannot be reached: the model gives {:.4g} MPa at "
                                     "D = {:g}, the highest density it represents",
                                     *request.target_pressure * 1e-6, curve.points.back().upper_punch_pressure * 1e-6,
                                     max_modelled_density));
    curve.peak_tangential_force.resize(model.cohorts.size());
    problem.tangential_forces(load.stretch, y.data(), curve.peak_tangential_force.data());
    curve.peak_stretch = load.stretch;
    curve.peak_pressure = curve.points.back().upper_punch_pressure;
    curve.unload_end_stretch = load.stretch;
    if (request.unload) {
        const double threshold = unloading_end_fraction * curve.peak_pressure;  // DESIGN 1.6, as in DEM
        const double end_guess = unloading_end_guess(model, request.die, load.stretch, threshold);
        const PhaseEnd unload = phase_run(Phase::unload, load.stretch, 1.0, end_guess, threshold);
        curve.unload_end_stretch = unload.stretch;
        if (request.reload) {
            const PhaseEnd reload = phase_run(Phase::reload, unload.stretch, density_limit, load.stretch,
                                              request.target_pressure.value_or(0.0));
            if (!reload.stopped && !request.target_density)
                throw InputError("reloading cannot reach the target pressure again below the highest modelled density");
        }
    }
    if (paths) {
        paths->add_stats(curve.stats);
    } else {
        integrator->add_stats(curve.stats);
        cohort_integrator->add_stats(curve.stats);
    }
    if (decoupled) curve.stats.name += " (cohort by cohort)";
    return curve;
}

Curve run_curve(const MediumModel& model, const CurveRequest& request, IntegratorKind kind) {
    Curve curve = kind == IntegratorKind::algebraic ? algebraic_curve(model, request)
                                                     : integrate_curve(model, request, kind);
    warn_full_density(curve);
    return curve;
}

}  // namespace granpress::medium
