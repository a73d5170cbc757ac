#pragma once
// Drives one contact's normal law along prescribed overlap waypoints: the press-and-withdraw
// test every contact law needs first (as MercuryDPM's unit tests do).
#include <vector>

#include "granpress/contact/normal.hpp"

namespace granpress::contact {

struct PathSample {
    double overlap = 0.0;
    NormalState state;
};

// Linear steps between waypoints (`steps_per_segment` each); the first waypoint is included.
inline std::vector<PathSample> walk_overlap_path(const NormalLaw& law, const std::vector<double>& waypoints,
                                                 int steps_per_segment) {
    std::vector<PathSample> out;
    if (waypoints.empty()) return out;
    NormalHistory history;
    auto visit = [&](double overlap) {
        const NormalState s = evaluate_normal(law, overlap, history);
        history = s.history;
        out.push_back({overlap, s});
    };
    visit(waypoints.front());
    for (std::size_t w = 1; w < waypoints.size(); ++w) {
        const double from = waypoints[w - 1], to = waypoints[w];
        for (int k = 1; k <= steps_per_segment; ++k) visit(from + (to - from) * k / steps_per_segment);
    }
    return out;
}

// Net work done on the contact along the path, ∫F dδ by the trapezoid rule: the dissipated
// energy when the path ends where it started.
inline double path_work(const std::vector<PathSample>& path) {
    double work = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
        work += 0.5 * (path[i].state.force + path[i - 1].state.force) * (path[i].overlap - path[i - 1].overlap);
    return work;
}

}  // namespace granpress::contact
