#pragma once
// Settings of a die-compaction run that the scenario card's [dem] section gives (DESIGN 3.1);
// io/dem_card.cpp reads and validates them, flags override them.
#include <cstdint>
#include <vector>

#include "granpress/material/material.hpp"

namespace granpress::dem {

struct FillSettings {
    double insertion_fraction = 0.2;   // solid fraction of the tall column the spheres are dropped into
    double damping_ratio = 0.3;        // ζ of the normal damping while settling
    double kinetic_ratio = 1e-4;       // settled when translational KE / Σ m g d falls below this
    double time_step_factor = 0.04;    // of the Rayleigh time: impacts of small on large spheres bind it
    double max_time = 2.0;             // s of settling before giving up (NumericalError)
};

struct RunSettings {
    std::uint64_t seed = 1;
    double time_step_factor = 0.1;  // dt = factor · Rayleigh time of the smallest sphere
    double density_scaling = 1.0;   // S ≥ 1: inertia scaled for quasi-static loading (DESIGN 1.7)
    double damping_ratio = 0.0;     // ζ of the bed's viscous normal damping during compaction
    double skin_ratio = 0.1;        // Verlet skin / smallest diameter
    double gravity = 9.81;          // m/s², along −z
    NormalModel normal_model = NormalModel::thornton_ning_capped;
    int curve_samples = 1000;       // curve rows per bed height of punch travel
    std::vector<double> snapshot_densities;  // relative densities on loading for VTU/contact snapshots
    FillSettings fill;
    long rebuild_every = 0;  // > 0: also rebuild the neighbour list every n steps (tests)
    long parallel_threshold = 2048;  // see EngineSettings
};

}  // namespace granpress::dem
