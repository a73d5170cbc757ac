#pragma once
// Particles renumbered in space order, once a bed has formed (DESIGN 1.7: the loops split the
// particles between the threads by blocks of indices). The insertion numbers a cloud by cells of
// the tall column; the fill then packs it into a bed five times lower, and a block of indices
// becomes a set of scattered layers. Numbered again in slabs of the bed itself, a thread's
// particles are its own pairs' particles but at one plane, and neighbours have nearby indices:
// on the reference bed two threads took 412-414 against 435-448 us per step while passing data
// between the cores was dear, 327 against 322 us while it was not (one thread: unchanged).
// What the threads still pass each other is the pairs across that plane, so the slabs run across
// the bed where its section is smallest (slab_axis). A die bed is mostly lower than it is wide: the
// reference bed, 2.4 mm high in a 10 mm die, has 1242 of its 14,584 pairs across the middle
// index in slabs along z and 358 in slabs along x. bench_dem, three rounds alternating with the
// slabs along z, core-to-core round trips of 320-450 ns: two threads 251-256 against 285-286 us
// per step, parallel efficiency 0.80-0.84 against 0.69-0.72; one thread 405-411 against 395-401 us.
// The engine state is carried over whole (every contact keeps its history), so the physics goes
// on unchanged; only the order of the per-particle sums, hence the round-off, changes.
#include <cstdint>
#include <vector>

#include "granpress/dem/simulation_state.hpp"

namespace granpress::dem {

// The axis (0 x, 1 y, 2 z) whose plane through the median centre the fewest spheres straddle: the
// smallest section of the bed, where slabs along that axis split it. Ties keep z, then x.
int slab_axis(const Particles& particles);

// order[new index] = old index: by slabs along `axis`, rows along y (x for slabs along y), then the
// last axis, of cells `cell` wide (stable: particles of one cell keep their order). No two particles
// share an index.
std::vector<std::uint32_t> spatial_order(const Particles& particles, double cell, int axis);

// The same state with particle order[k] renamed k. A pair whose ends swap keeps its history as
// seen from its new first particle: the tangential spring and the rolling torque change sign,
// which the contact laws mirror exactly. Throws std::invalid_argument if `order` is no permutation.
SimulationState renumbered(const SimulationState& state, const std::vector<std::uint32_t>& order);

// The state renumbered in the spatial order of cells one smallest diameter wide, in slabs along its
// slab_axis (the reference bed, smallest diameter 200 um, on two threads: 409 us per step with these
// cells, 414 with 400 um cells, 465 with 1 mm ones, slabs along z; measured on copies of the bed
// without their histories). A copy: the two states stand side by side for a moment, which a loose
// bed just settled affords within the memory estimate made for the dense one (dem/memory_estimate.hpp).
SimulationState renumbered_by_slabs(const SimulationState& state);

}  // namespace granpress::dem
