#pragma once
// Checks of a DEM state that no valid run can fail (issue 7): every particle finite, no contact
// overlapping by more than the smaller radius, and no more kinetic energy than the work put into
// the bed. A run that fails one has diverged — or, for an overlap beyond the radius reached
// slowly under a large force, has crushed a granule past the contact law's range: it stops with
// NumericalError (exit 3) saying which, naming the step, the particle and what to change, before
// any row of the broken state is written.
#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

// `energy_supplied`: kinetic + elastic energy at the start plus the work of the punch and of
// gravity since, J. `energy_floor`: a kinetic energy too small to mean anything, J (the bed's
// weight times a granule diameter, say), so that a bed at rest with nothing supplied passes.
void check_bed_health(const Simulation& sim, double energy_supplied, double energy_floor);

// The energy_floor of every caller: a thousandth of lifting each granule by its diameter and of
// moving it at the punch speed, J (a kinetic energy below it is noise, not a blow-up).
double kinetic_noise_floor(const Simulation& sim, double gravity, double punch_speed);

}  // namespace granpress::dem
