#pragma once
// One phase of the protocol solved cohort-wise (CohortPaths: closed-form stick and slip solutions,
// events as roots of closed-form functions) instead of by a time-stepping integrator: the bed is
// summed on the scan nodes of the phase, and the stop (target pressure, or the unloading threshold of
// DESIGN 1.6) is the root of the summed upper-punch pressure on the one node interval that brackets
// it, each cohort evaluated there from its own events. Exact to rounding; no tolerance to choose.
#include <vector>

#include "granpress/medium/cohort_paths.hpp"
#include "granpress/medium/phase_grid.hpp"

namespace granpress::medium {

PhaseEnd cohortwise_phase(CompactionProblem& problem, CohortPaths& paths, const DieColumn& die, Curve& curve,
                          std::vector<double>& y, Phase phase, double from, double limit, double grid_end,
                          double stop_pressure, int points);

}  // namespace granpress::medium
