#pragma once
// An upper estimate of the engine's heap for a bed of n granules, so that a request that cannot
// fit is refused before the filling allocates anything (issue 7). It counts the same arrays as
// Simulation::memory_bytes() with a generous number of candidate pairs per granule and room for
// vector growth; tests check it bounds the measured figure of a dense bed.
namespace granpress::dem {

double estimated_memory_bytes(long particle_count);

}  // namespace granpress::dem
