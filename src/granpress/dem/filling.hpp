#pragma once
// Filling the die (DESIGN 1.7): random insertion of spheres drawn from the size distribution
// into a tall column, then settling under gravity with damping until the kinetic energy is a
// small fraction of Σ m g d
// (translational: spin about a contact normal is undamped in these laws). Seeded: the same seed gives the same bed.
#include <cstdint>
#include <functional>
#include <random>

#include "granpress/dem/particles.hpp"
#include "granpress/dem/run_settings.hpp"
#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

// Spheres at random, non-overlapping positions inside a cylinder of radius `die_radius` above
// z = 0, the column as tall as needed for the insertion fraction. Throws NumericalError if the
// column cannot take them.
Particles insert_spheres(const Material& m, double die_radius, long count, double density, double insertion_fraction,
                         std::mt19937_64& rng);

struct FillResult {
    double settle_time = 0.0;  // s
    long steps = 0;
    double kinetic_ratio = 0.0;  // at the end
    double column_height = 0.0;  // of the insertion
};

// Settling as a sequence of steps, so that a run can stop and be taken up again between two of
// them (checkpoints): everything settle_step() carries from one step to the next.
struct Settling {
    FillResult result;        // steps so far; settle_time once settled
    double start_time = 0.0;  // simulated time when settling began, s
    double fall_time = 0.0;   // free-fall time of the highest sphere, s: nothing settles before it
};
Settling begin_settling(const Simulation& sim, double gravity);
// One step; every 50 steps the kinetic ratio is checked (and passed to `on_check`). True once
// settled; NumericalError past fill.max_time.
bool settle_step(Simulation& sim, Settling& settling, const FillSettings& fill, double gravity,
                 const std::function<void(double)>& on_check = {});

// Runs `sim` (its damping set to the fill's) until settled; leaves the upper punch where it was.
// `on_check` (if set) is called with the kinetic ratio at every check; it may throw Interrupted.
FillResult settle(Simulation& sim, const FillSettings& fill, double gravity,
                  const std::function<void(double)>& on_check = {});

// Translational KE / Σ m_i g d_i: the settling criterion.
double kinetic_ratio(const Simulation& sim, double gravity);

}  // namespace granpress::dem
