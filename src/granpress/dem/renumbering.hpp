#pragma once
// Particles renumbered in space order, once a bed has formed (DESIGN 1.7: the loops split the
// particles between the threads by blocks of indices). The insertion numbers a cloud by cells of
// the tall column; the fill then packs it into a bed five times lower, and a block of indices
// becomes a set of scattered layers. Numbered again in slabs of the bed itself, a thread's
// particles are its own pairs' particles but at one plane, and neighbours have nearby indices:
// on the reference bed two threads took 412-414 against 435-448 us per step while passing data
// between the cores was dear, 327 against 322 us while it was not (one thread: unchanged).
// The engine state is carried over whole (every contact keeps its history), so the physics goes
// on unchanged; only the order of the per-particle sums, hence the round-off, changes.
#include <cstdint>
#include <vector>

#include "granpress/dem/simulation_state.hpp"

namespace granpress::dem {

// order[new index] = old index: by slabs along z, rows along y, then x, of cells `cell` wide
// (stable: particles of one cell keep their order). No two particles share an index.
std::vector<std::uint32_t> spatial_order(const Particles& particles, double cell);

// The same state with particle order[k] renamed k. A pair whose ends swap keeps its history as
// seen from its new first particle: the tangential spring and the rolling torque change sign,
// which the contact laws mirror exactly. Throws std::invalid_argument if `order` is no permutation.
SimulationState renumbered(const SimulationState& state, const std::vector<std::uint32_t>& order);

// The state renumbered in the spatial order of cells one smallest diameter wide (the reference bed,
// smallest diameter 200 um, on two threads: 409 us per step with these cells, 414 with 400 um cells,
// 465 with 1 mm ones; measured on copies of the bed without their histories). A copy: the two
// states stand side by side for a moment, which a loose bed just settled affords within the memory
// estimate made for the dense one (dem/memory_estimate.hpp).
SimulationState renumbered_by_slabs(const SimulationState& state);

}  // namespace granpress::dem
