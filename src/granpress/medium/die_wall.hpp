#pragma once
// Die-wall friction by the slice column over the bed height (DESIGN 1.6):
// dσz/dz = −(4 μw / Ddie) · sgn(slip) · K σz with K = σrr/σzz from the medium's own state.
// The homogeneous medium state is taken as the column's MEAN axial stress; the punch pressures
// follow from the exponential profile. On loading (bed slides down the wall) this is Janssen,
// P_lower = P_upper exp(−β); on unloading the bed expands upward, the friction reverses and
// P_lower = P_upper exp(+β). β = 4 μw K H / Ddie.
#include <cmath>
#include <numbers>

#include "granpress/material/process.hpp"

namespace granpress::medium {

struct DieColumn {
    double die_diameter = 0.0;    // m; 0: no die wall modelled (β = 0)
    double initial_height = 0.0;  // H0, m
    double wall_friction = 0.0;   // μw
};

// The column of a scenario: the bed height H0 from the fill height, or from the particle count
// at the initial density (solid volume / D0 over the die area). No fill given: no die wall.
inline DieColumn die_column(const Die& die, const Fill& fill, double wall_friction, double initial_density,
                            double mean_particle_volume) {
    if (!(die.diameter > 0.0) || (!fill.fill_height && !fill.particle_count)) return {};
    const double area = 0.25 * std::numbers::pi * die.diameter * die.diameter;
    const double height = fill.fill_height ? *fill.fill_height
                                           : static_cast<double>(*fill.particle_count) * mean_particle_volume /
                                                 (initial_density * area);
    return {die.diameter, height, wall_friction};
}

struct PunchPressures {
    double upper = 0.0, lower = 0.0;
    double janssen_exponent = 0.0;  // β (signed: > 0 loading, < 0 unloading)
};

// `loading` is the direction of punch motion (true: compressing). mean_axial = σzz of the medium.
inline PunchPressures punch_pressures(const DieColumn& die, double stretch, double mean_axial, double mean_radial,
                                      bool loading) {
    PunchPressures p{mean_axial, mean_axial, 0.0};
    if (die.die_diameter <= 0.0 || die.wall_friction <= 0.0 || mean_axial <= 0.0) return p;
    const double k = mean_radial / mean_axial;
    const double beta = (loading ? 1.0 : -1.0) * 4.0 * die.wall_friction * k * die.initial_height * stretch /
                        die.die_diameter;
    // mean of P_upper exp(−β z/H) over z ∈ [0, H] = P_upper (1 − e^{−β})/β
    const double mean_over_upper = std::abs(beta) < 1e-8 ? 1.0 - 0.5 * beta : -std::expm1(-beta) / beta;
    p.upper = mean_axial / mean_over_upper;
    p.lower = p.upper * std::exp(-beta);
    p.janssen_exponent = beta;
    return p;
}

}  // namespace granpress::medium
