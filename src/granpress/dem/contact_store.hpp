#pragma once
// The flat store of sphere–sphere contacts (DESIGN 1.7): candidate pairs (i < j) sorted by
// (i, j), each with its history and the outcome of the last force evaluation. Rebuilding the
// candidate list merges the old histories in; a history is dropped only by the physical rule of
// DESIGN 1.2 (surfaces apart by more than g_hist), never because a pair left the skin.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "granpress/dem/contact_kernel.hpp"

namespace granpress::dem {

// What a touching pair adds to its two particles, in one record: the per-particle sum reads one
// or two cache lines per contact instead of one per array.
struct PairForces {
    Vec3 on_first;          // force on the first particle (the second gets −F)
    std::array<Vec3, 2> torque;  // [0] on the first particle, [1] on the second: indexed, not branched on
    double bound_stiffness = 0.0;  // kn,el + 3.5 kt (DESIGN 1.7)
};

struct PairContacts {
    std::vector<std::uint32_t> first, second;  // i < j
    std::vector<ContactHistory> history;
    // Outcome of the last evaluation (zero for pairs not touching). The overlap and the elastic
    // energy are not stored: Simulation::pair_overlap and elastic_energy give them from the
    // positions, histories and regimes, with the engine's own arithmetic (issue 4: heap).
    std::vector<PairForces> forces;
    std::vector<double> normal_force;
    std::vector<contact::Regime> regime;

    // Per-particle lists of (contact, is_first), each in increasing contact order, so that every
    // particle sums its contacts in one fixed order whatever the thread count.
    std::vector<std::uint32_t> particle_offset;
    std::vector<std::uint32_t> particle_entry;  // contact index << 1 | (1 if the particle is first)

    std::size_t size() const { return first.size(); }

    // Replaces the candidate list by `pairs` (sorted, unique) for `particle_count` particles;
    // histories of pairs present before are kept, and so are pairs absent from `pairs` whose
    // history is still alive. `threaded`: by the OpenMP team (the same store).
    void rebuild(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, std::size_t particle_count,
                 bool threaded = false);
    // Makes particle_offset and particle_entry again from first and second.
    void index_particles(std::size_t particle_count);
};

}  // namespace granpress::dem
