#include "granpress/medium/cohortwise_phase.hpp"

#include <algorithm>

#include "granpress/medium/bracketed_root.hpp"

namespace granpress::medium {

PhaseEnd cohortwise_phase(CompactionProblem& problem, CohortPaths& paths, const DieColumn& die, Curve& curve,
                          std::vector<double>& y, Phase phase, double from, double limit, double grid_end,
                          double stop_pressure, int points) {
    problem.set_stop_pressure(0.0);  // located here, not by the problem's event function
    problem.begin_phase(phase, from, y.data());
    paths.begin_phase(from, y.data());
    const MediumModel& model = problem.model();
    const double direction = problem.direction(), initial_density = model.settings.initial_density;
    auto upper = [&](double stretch, const BedSample& b) {
        return punch_pressures(die, stretch, b.stress.axial, b.stress.radial, direction < 0.0).upper;
    };
    auto point = [&](double stretch, const BedSample& b, double work) {
        const PunchPressures punch = punch_pressures(die, stretch, b.stress.axial, b.stress.radial, direction < 0.0);
        CurvePoint out = curve_point(phase, stretch, initial_density, b.stress, punch);
        out.coordination_number = closure_coordination(model, b.stress.coordination,
                                                       initial_density / std::min(problem.min_stretch(), stretch));
        out.fraction_sliding = b.sliding;
        out.punch_work = work;
        return out;
    };
    const BedSample first = paths.bed_at(from);
    if (curve.points.empty()) curve.points.push_back(point(from, first, y[0]));

    const std::vector<double> nodes = scan_nodes(from, limit, grid_end, points, direction);
    double previous = from, previous_pressure = upper(from, first), previous_work = y[0];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const double stretch = nodes[i];
        const BedSample b = paths.advance(stretch);
        const double pressure = upper(stretch, b);
        // Work per initial volume, dw = −P_upper dλ: trapezoid on the nodes, as the algebraic solver.
        const double work = previous_work - 0.5 * (pressure + previous_pressure) * (stretch - previous);
        const bool crossed =
            stop_pressure > 0.0 && (direction < 0.0 ? pressure >= stop_pressure : pressure <= stop_pressure);
        if (crossed) {
            ++curve.stats.events;
            auto f = [&](double l) { return upper(l, paths.bed_at(l)) - stop_pressure; };
            const double at = bracketed_root(f, previous, stretch, previous_pressure - stop_pressure,
                                             pressure - stop_pressure);
            const BedSample end = paths.bed_at(at);
            const double end_pressure = upper(at, end);
            paths.write_state(at, y.data());
            y[0] = previous_work - 0.5 * (end_pressure + previous_pressure) * (at - previous);
            curve.points.push_back(point(at, end, y[0]));
            return {at, true};
        }
        if (output_node(i, nodes.size(), points)) curve.points.push_back(point(stretch, b, work));
        previous = stretch;
        previous_pressure = pressure;
        previous_work = work;
    }
    paths.write_state(limit, y.data());
    y[0] = previous_work;
    return {limit, false};
}

}  // namespace granpress::medium
