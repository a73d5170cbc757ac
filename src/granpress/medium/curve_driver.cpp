// The protocol driver for the integrators (DESIGN 1.6): phases load → unload → reload, each
// integrated in λ from breakpoint to breakpoint; events (slip onset, re-stick, stop) by the
// integrator's root finding; a restart of the integrator at every mode switch.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/material/process.hpp"
#include "granpress/medium/compaction_problem.hpp"
#include "granpress/medium/cvode_integrator.hpp"
#include "granpress/medium/odeint_integrator.hpp"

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

struct PhaseEnd {
    double stretch;
    bool stopped;  // the stop event fired (else the limit was reached)
};

PhaseEnd integrate_phase(CompactionProblem& problem, Integrator& integrator, Curve& curve, std::vector<double>& y,
                         std::vector<int>& flags, Phase phase, double from, double limit, double grid_end,
                         double stop_pressure, int points) {
    problem.set_stop_pressure(stop_pressure);
    problem.begin_phase(phase, from, y.data());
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
    std::unique_ptr<Integrator> integrator;
    if (kind == IntegratorKind::cvode) integrator = std::make_unique<CvodeIntegrator>(request.relative_tolerance);
    else integrator = std::make_unique<OdeintIntegrator>(request.relative_tolerance);

    Curve curve;
    curve.stats.name = integrator_name(kind);
    CompactionProblem problem(model, request.die);
    std::vector<double> y(static_cast<std::size_t>(problem.size()), 0.0);
    std::vector<int> flags(static_cast<std::size_t>(problem.root_count()), 0);
    const double floor = model.settings.initial_density / max_modelled_density;
    const double density_limit = request.target_density ? model.settings.initial_density / *request.target_density : floor;

    // Output grid ends from the frictionless closed form (friction only makes the bed stiffer).
    // (If the frictionless bed cannot reach the target, friction may: let the integrator decide.)
    double peak_guess = density_limit;
    try {
        peak_guess = loading_end_stretch(model, request, request.die, 1.0, 1.0);
    } catch (const InputError&) {
        if (request.target_density) throw;
    }
    const PhaseEnd load = integrate_phase(problem, *integrator, curve, y, flags, Phase::load, 1.0, density_limit,
                                          peak_guess, request.target_pressure.value_or(0.0), request.points);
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
        const double end_guess = unloading_end_stretch(model, request.die, load.stretch, threshold);
        const PhaseEnd unload = integrate_phase(problem, *integrator, curve, y, flags, Phase::unload, load.stretch,
                                                1.0, end_guess, threshold, request.points);
        curve.unload_end_stretch = unload.stretch;
        if (request.reload) {
            const PhaseEnd reload =
                integrate_phase(problem, *integrator, curve, y, flags, Phase::reload, unload.stretch, density_limit,
                                load.stretch, request.target_pressure.value_or(0.0), request.points);
            if (!reload.stopped && !request.target_density)
                throw InputError("reloading cannot reach the target pressure again below the highest modelled density");
        }
    }
    integrator->add_stats(curve.stats);
    return curve;
}

Curve run_curve(const MediumModel& model, const CurveRequest& request, IntegratorKind kind) {
    Curve curve = kind == IntegratorKind::algebraic ? algebraic_curve(model, request)
                                                     : integrate_curve(model, request, kind);
    warn_full_density(curve);
    return curve;
}

}  // namespace granpress::medium
