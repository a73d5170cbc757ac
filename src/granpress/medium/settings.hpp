#pragma once
// What the effective-medium model is asked to represent (DESIGN 1.6, keys of DESIGN 3.1 [medium]).
// Plain data; io/medium_card.cpp fills it from a card, cli/curve.cpp from flags.
#include <vector>

#include "granpress/material/material.hpp"

namespace granpress::medium {

enum class ClosureKind {
    linear,          // Z(D) = Z0 + k (D − D0): births uniform in c while D exceeds its maximum
    neighbour_shell  // cumulative neighbour count N(r) of the initial bed: contacts form when gaps close
};

struct ClosureSettings {
    ClosureKind kind = ClosureKind::linear;
    double initial_coordination = 6.0;  // Z0: contacts per particle touching at D0
    double coordination_slope = 0.0;    // k = dZ/dD (linear)
    // Linear births are discretised in the birth density on [D0, birth_density_limit] (midpoints):
    // a curve that passes the limit stops with a message instead of silently losing births.
    double birth_density_limit = 1.0;
    // Neighbour shell, power law N(r) = Z0 + A (r/2R − 1)^α up to r/2R − 1 = shell_max_gap.
    double shell_amplitude = 0.0;  // A
    double shell_exponent = 0.5;   // α
    double shell_max_gap = 0.5;    // pairs further apart are not represented
    // Or a measured table (r/2R, N(r)), strictly increasing in both; first row r/2R = 1, N = Z0.
    std::vector<double> table_distance_ratio, table_count;
};

struct MediumSettings {
    NormalModel model = NormalModel::thornton_ning_capped;
    double initial_density = 0.64;  // D0, mass-based (DESIGN 1.6)
    ClosureSettings closure;
    // Gauss–Legendre nodes in u, c = cos θ0 = 1 − (1 − u)² (medium_model.cpp). 0: automatic, the counts
    // proven by node doubling (tests/medium/test_convergence.cpp): 20 for beds with a size distribution,
    // 40 for a bed of one size, whose single cap kink in c is sharper.
    int orientation_nodes = 0;
    int gap_nodes = 8;           // birth nodes (linear, k > 0) or nodes in u = (N − Z0)/A (shell)
    int size_classes = 3;        // quadrature nodes per contact end's size (size_classes.hpp: n² pair types per component)
};

}  // namespace granpress::medium
