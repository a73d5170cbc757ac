// The frictionless curve in closed form (DESIGN 1.6): the oracle for both integrators.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/material/process.hpp"
#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/bracketed_root.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/phase_grid.hpp"

namespace granpress::medium {

CurvePoint curve_point(Phase phase, double stretch, double initial_density, const BedStress& bed,
                       const PunchPressures& punch) {
    CurvePoint out;
    out.phase = phase;
    out.stretch = stretch;
    out.relative_density = initial_density / stretch;
    out.axial_pressure = bed.axial;
    out.radial_pressure = bed.radial;
    out.upper_punch_pressure = punch.upper;
    out.lower_punch_pressure = punch.lower;
    out.coordination_number = bed.coordination;
    out.fraction_elastic = bed.fraction_elastic;
    out.fraction_plastic = bed.fraction_plastic;
    out.fraction_unloading = bed.fraction_unloading;
    out.fraction_capped = bed.fraction_capped;
    out.fraction_separated = bed.fraction_separated;
    return out;
}

namespace {

// The frictionless bed with the cohorts' histories given (those at min_stretch ≤ stretch), or, if
// `histories` is null, evaluated here. `here` and `at_min` hold the orientation nodes (scratch).
BedStress bed_with(const MediumModel& model, double stretch, double min_stretch, const contact::NormalHistory* histories,
                   std::vector<OrientationPoint>& here, std::vector<OrientationPoint>& at_min) {
    BedStress b;
    orientation_points(model, stretch, here);
    if (min_stretch < stretch && !histories) orientation_points(model, min_stretch, at_min);
    for (std::size_t k = 0; k < model.cohorts.size(); ++k) {
        const Cohort& c = model.cohorts[k];
        if (!ever_touched(c, min_stretch)) continue;
        const PairType& pair = model.pairs[static_cast<std::size_t>(c.pair)];
        const std::size_t j = static_cast<std::size_t>(c.orientation);
        // History: the largest overlap of a strain-controlled contact is its overlap at min λ.
        contact::NormalHistory history;
        if (min_stretch < stretch)
            history = histories ? histories[k] : evaluate_cohort(pair, c, contact::NormalHistory{}, at_min[j]).normal.history;
        // Apart (δ ≤ δp, exactly the law's separated branch): the law's zero force would add +0.0 to the
        // stresses, so only the contact is counted, as add_cohort counts it. Most of an unloaded bed.
        if (cohort_overlap(pair, c, here[j]) <= contact::touching_overlap(pair.law.normal, history)) {
            b.coordination += c.weight;
            b.fraction_separated += c.weight;
            continue;
        }
        add_cohort(b, c, evaluate_cohort_in_phase(pair, c, history, here[j]), 0.0);
    }
    finish_bed(b, model, model.settings.initial_density / stretch);
    b.coordination = closure_coordination(model, b.coordination, model.settings.initial_density / min_stretch);
    return b;
}

}  // namespace

BedStress frictionless_bed(const MediumModel& model, double stretch, double min_stretch) {
    std::vector<OrientationPoint> here, at_min;
    return bed_with(model, stretch, min_stretch, nullptr, here, at_min);
}

namespace {

struct Evaluator {
    Evaluator(const MediumModel& m, const DieColumn& d) : model(m), die(d) {}
    const MediumModel& model;
    const DieColumn& die;
    // Reloading from this stretch (NaN: not reloading): a contact whose surfaces came apart there by
    // more than g_hist, its centres beyond first touch, has forgotten its history (DESIGN 1.2), the
    // rule of CompactionProblem::begin_phase, so the reloading curve is the same problem's.
    double reload_from = std::numeric_limits<double>::quiet_NaN();
    // Unloading (and reloading) evaluations all share the histories at the peak: computed once per
    // min_stretch.
    mutable double history_stretch = std::numeric_limits<double>::quiet_NaN();
    mutable std::vector<contact::NormalHistory> histories;
    mutable std::vector<OrientationPoint> here, at_min;  // bed_with's scratch
    BedStress bed(double stretch, double min_stretch) const {
        if (!(min_stretch < stretch)) return bed_with(model, stretch, min_stretch, nullptr, here, at_min);
        if (min_stretch != history_stretch) {
            histories.resize(model.cohorts.size());
            orientation_points(model, min_stretch, at_min);
            for (std::size_t k = 0; k < model.cohorts.size(); ++k) {
                const Cohort& c = model.cohorts[k];
                const PairType& pair = model.pairs[static_cast<std::size_t>(c.pair)];
                histories[k] = evaluate_cohort(pair, c, {}, at_min[static_cast<std::size_t>(c.orientation)]).normal.history;
                if (std::isnan(reload_from)) continue;
                const double overlap = evaluate_cohort(pair, c, histories[k], reload_from).overlap;
                if (overlap < 0.0 && contact::history_expired(pair.law.normal, histories[k], overlap, pair.law.history_gap))
                    histories[k] = contact::NormalHistory{};
            }
            history_stretch = min_stretch;
        }
        return bed_with(model, stretch, min_stretch, histories.data(), here, at_min);
    }
    double upper(double stretch, double min_stretch, bool loading) const {
        const BedStress b = bed(stretch, min_stretch);
        return punch_pressures(die, stretch, b.axial, b.radial, loading).upper;
    }
    CurvePoint point(Phase phase, double stretch, double min_stretch) const {
        const BedStress b = bed(stretch, min_stretch);
        const PunchPressures p = punch_pressures(die, stretch, b.axial, b.radial, phase != Phase::unload);
        return curve_point(phase, stretch, model.settings.initial_density, b, p);
    }
};

// Bits of the phase-end guesses (loading_end_guess, unloading_end_guess).
constexpr int grid_guess_bits = 24;

// Output from `from` to `to` on the scan grid every solver uses (phase_grid.hpp: spaced for the
// phase-end guess `grid_end`, ending at `to`), so that the solvers' curves compare point by point;
// the work by the trapezoid rule on the grid's nodes.
void sample(const Evaluator& e, Curve& curve, Phase phase, double from, double to, double grid_end, double min_stretch,
            int points) {
    auto at = [&](double stretch) { return e.point(phase, stretch, std::min(min_stretch, stretch)); };
    if (curve.points.empty()) curve.points.push_back(at(from));  // else the phase start is the last point already
    CurvePoint previous = curve.points.back();
    const std::vector<double> nodes = scan_nodes(from, to, grid_end, points, to < from ? -1.0 : 1.0);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        CurvePoint p = at(nodes[i]);
        p.punch_work = previous.punch_work -
                       0.5 * (p.upper_punch_pressure + previous.upper_punch_pressure) * (p.stretch - previous.stretch);
        if (output_node(i, nodes.size(), points)) curve.points.push_back(p);
        previous = p;
    }
}

// Where frictionless loading from `start_stretch` with the bed of `e` (its histories: those of a
// reloading bed too) reaches the request's target: {the grid guess, the root}. The guess (grid_guess_bits)
// lies past the target, never short of it: the grid's last node is then beyond the stop, which every
// solver locates before it, and the phase has the same number of points whichever way the last bits of
// its sums round. A target density is closed form: both are it.
std::pair<double, double> loading_ends(const Evaluator& e, const CurveRequest& request, double start_stretch,
                                       double min_stretch) {
    const MediumModel& model = e.model;
    const double floor = model.settings.initial_density / max_modelled_density;
    if (request.target_density) {
        if (*request.target_density > max_modelled_density)
            throw InputError(fmt::format("target density {:g} is above what the affine model represents ({:g})",
                                         *request.target_density, max_modelled_density));
        if (*request.target_density <= model.settings.initial_density)
            throw InputError(fmt::format("target density {:g} is not above the initial density {:g}",
                                         *request.target_density, model.settings.initial_density));
        const double stretch = model.settings.initial_density / *request.target_density;
        return {stretch, stretch};
    }
    const double target = *request.target_pressure;
    auto f = [&](double l) { return e.upper(l, std::min(min_stretch, l), true) - target; };
    const double f_floor = f(floor);
    if (f_floor < 0.0)
        throw InputError(fmt::format("target pressure {:.4g} MPa cannot be reached: the model gives {:.4g} MPa at "
                                     "D = {:g}, the highest density it represents",
                                     target * 1e-6, (f_floor + target) * 1e-6, max_modelled_density));
    return guess_and_root(f, floor, start_stretch, f_floor, f(start_stretch), grid_guess_bits, BracketEnd::side_of_a);
}

// Where frictionless unloading from `peak_stretch` falls to `threshold`: {the grid guess, the root}, the
// guess past the end as loading_ends'.
std::pair<double, double> unloading_ends(const Evaluator& e, double peak_stretch, double threshold) {
    auto g = [&](double l) { return e.upper(l, peak_stretch, false) - threshold; };
    const double at_peak = g(peak_stretch), at_start = g(1.0);
    if (at_peak <= 0.0) return {peak_stretch, peak_stretch};
    if (at_start > 0.0) return {1.0, 1.0};
    return guess_and_root(g, peak_stretch, 1.0, at_peak, at_start, grid_guess_bits, BracketEnd::side_of_b);
}

}  // namespace

double loading_end_guess(const MediumModel& model, const CurveRequest& request, const DieColumn& die) {
    return loading_ends(Evaluator(model, die), request, 1.0, 1.0).first;
}

double unloading_end_guess(const MediumModel& model, const DieColumn& die, double peak_stretch, double threshold) {
    return unloading_ends(Evaluator(model, die), peak_stretch, threshold).first;
}

Curve algebraic_curve(const MediumModel& model, const CurveRequest& request) {
    for (const auto& p : model.pairs)
        if (p.law.tangential.friction > 0.0)
            throw InputError("the algebraic (closed-form) solver is the frictionless oracle: the material has "
                             "sliding_friction > 0; use --integrator cohortwise, cvode or odeint");
    Curve curve;
    curve.stats.name = "algebraic";
    const Evaluator e(model, request.die);
    // Each phase ends at its root, on the grid of the guess the other solvers take (curve_driver).
    const auto [peak_guess, peak] = loading_ends(e, request, 1.0, 1.0);
    sample(e, curve, Phase::load, 1.0, peak, peak_guess, 1.0, request.points);
    curve.peak_stretch = peak;
    curve.peak_pressure = curve.points.back().upper_punch_pressure;
    curve.unload_end_stretch = peak;
    if (!request.unload) return curve;
    // Unloading ends at 1e-4 of the peak (DESIGN 1.6); near λ = 1 every contact has opened.
    const double threshold = unloading_end_fraction * curve.peak_pressure;
    const auto [end_guess, end] = unloading_ends(e, peak, threshold);
    sample(e, curve, Phase::unload, peak, end, end_guess, peak, request.points);
    curve.unload_end_stretch = end;
    if (!request.reload) return curve;
    Evaluator reloading(model, request.die);
    reloading.reload_from = end;
    const double reload_end = loading_ends(reloading, request, end, peak).second;
    sample(reloading, curve, Phase::reload, end, reload_end, peak, peak, request.points);
    return curve;
}

}  // namespace granpress::medium
