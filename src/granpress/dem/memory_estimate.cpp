#include "granpress/dem/memory_estimate.hpp"

#include <cstdint>

#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

double estimated_memory_bytes(long particle_count) {
    // Dense random packings have ≈ 6 contacts per granule; with the Verlet skin the candidate
    // list holds a few more. 8 candidate pairs (16 partners) per granule bounds it.
    constexpr double pairs_per_particle = 8.0;
    // std::vector grows by doubling: an array filled one by one may hold up to twice what it uses
    // (the spheres as they are added, the neighbour search's lists). The contact store and the wall
    // lists are counted before they are filled and hold what they use; during a rebuild the merged
    // pairs and histories stand beside the old ones.
    constexpr double growth = 2.0;
    constexpr double particle_bytes = 6 * sizeof(Vec3) + 4 * sizeof(double);  // fields + rebuild reference + stability
    // A wall lists only the particles near it; as a bound, every particle listed by every wall, each
    // entry with what it adds to its particle in a force pass (force, torque, stiffness).
    constexpr double wall_bytes = wall_count * (sizeof(std::uint32_t) + sizeof(ContactHistory) + sizeof(double) +
                                                sizeof(contact::Regime) + 2 * sizeof(Vec3) + sizeof(double));
    constexpr double pair_bytes = 2 * sizeof(std::uint32_t) + sizeof(ContactHistory) + 3 * sizeof(Vec3) +
                                  2 * sizeof(double) + sizeof(contact::Regime) + 2 * sizeof(std::uint32_t);
    constexpr double merge_bytes = 2 * sizeof(std::uint32_t) + sizeof(ContactHistory);
    // The neighbour search's temporaries (pair list, cell of each granule, the members' five fields)
    // and the copies a run keeps (the filled bed and the reference positions of the contacts' output).
    constexpr double rebuild_bytes = pairs_per_particle * 2 * sizeof(std::uint32_t) + sizeof(long) + 5 * sizeof(double);
    constexpr double copies_bytes = 2 * sizeof(Vec3) + 2 * sizeof(double);
    const double per_particle = growth * particle_bytes + wall_bytes + copies_bytes +
                                pairs_per_particle * (pair_bytes + merge_bytes) + sizeof(std::uint32_t) +
                                growth * rebuild_bytes;
    return per_particle * static_cast<double>(particle_count);
}

}  // namespace granpress::dem
