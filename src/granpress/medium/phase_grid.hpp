#pragma once
// The scan nodes of one phase, shared by every solver that marches a phase node by node (cohort by
// cohort through an integrator, or cohort-wise in closed form): the output grid from the phase start
// to `grid_end` (the frictionless guess of where the phase ends), then on to the phase limit at the
// same spacing, the limit itself last. Identical grids let the solvers' curves be compared point by
// point.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace granpress::medium {

// Where a phase ended: at its stop event (target pressure, or the unloading threshold) or at its limit.
struct PhaseEnd {
    double stretch;
    bool stopped;
};

// `direction`: the sign of dλ in the phase (−1 loading, +1 unloading).
inline std::vector<double> scan_nodes(double from, double limit, double grid_end, int points, double direction) {
    std::vector<double> nodes;
    const int n = std::max(points, 2);
    const double spacing = (grid_end - from) / (n - 1);
    for (int i = 1; i < n; ++i) nodes.push_back(from + spacing * i);
    if (spacing != 0.0)
        for (double l = grid_end + spacing; direction < 0.0 ? l > limit : l < limit; l += spacing) nodes.push_back(l);
    while (!nodes.empty() && (direction < 0.0 ? nodes.back() <= limit : nodes.back() >= limit)) nodes.pop_back();
    nodes.push_back(limit);
    return nodes;
}

// Node i of `count` is an output point: the requested grid (all but its last, which is a guess)
// and the limit.
inline bool output_node(std::size_t i, std::size_t count, int points) {
    return i + 1 < static_cast<std::size_t>(std::max(points, 2)) || i + 1 == count;
}

}  // namespace granpress::medium
