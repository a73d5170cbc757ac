#pragma once
// Everything the DEM engine changes as it steps (DESIGN 1.7), as one plain struct: the engine's
// settings, the die, the spheres, the contact store with its order and histories, the wall
// contacts, the Verlet reference positions and the counters. A Simulation made from a copy of it
// continues with exactly the arithmetic of the one it was taken from (issue 7: checkpoints), so
// nothing that the next step reads may live outside it. No I/O: io/ encodes it.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "granpress/contact/contact_law.hpp"
#include "granpress/dem/contact_store.hpp"
#include "granpress/dem/particles.hpp"
#include "granpress/dem/walls.hpp"
#include "granpress/material/material.hpp"

namespace granpress::dem {

struct EngineSettings {
    double time_step = 0.0;         // s
    double density_scaling = 1.0;   // S: the particles' masses already carry it; kept for reports
    Vec3 gravity{0.0, 0.0, -9.81};  // m/s², never scaled with the density (DESIGN 1.7)
    double damping_ratio = 0.0;     // ζ of the viscous normal damping (DESIGN 1.4); 0: none
    double skin = 0.0;              // Verlet skin, m
    NormalModel normal_model = NormalModel::thornton_ning_capped;
    bool check_stability = true;    // stop when dt exceeds the per-particle bound (DESIGN 1.7)
    long rebuild_every = 0;         // > 0: rebuild the neighbour list every n steps as well (tests)
    // Loops shorter than this run on one thread: a fork and barrier cost more than the work, and
    // far more on a loaded machine. Results do not depend on it (bitwise).
    long parallel_threshold = 2048;
};

// The contacts of one wall: only the particles that can reach it before the lists are made again
// (Simulation::rebuild_wall_lists) and those that remember a contact with it, in increasing particle
// order. A dense bed has most particles far from every wall: per particle and wall this store held
// 89 bytes, a quarter of the engine's heap (issue 4). The overlap, the force on the particle and the
// elastic energy are not stored: Simulation::wall_overlap, wall_contact_force and elastic_energy give
// them from the position and the history with the engine's own arithmetic.
struct WallContacts {
    std::vector<std::uint32_t> particle;  // increasing
    std::vector<ContactHistory> history;
    std::vector<double> normal_force;     // pushes particle and wall apart
    std::vector<contact::Regime> regime;

    std::size_t size() const { return particle.size(); }
    // The first entry of a particle ≥ i (size() if none).
    std::size_t entry_at_or_after(std::size_t i) const {
        return static_cast<std::size_t>(
            std::lower_bound(particle.begin(), particle.end(), static_cast<std::uint32_t>(i)) - particle.begin());
    }
    // The entry of particle i, or size() if it has none (then it is apart from the wall, with no history).
    std::size_t find(std::uint32_t i) const {
        const std::size_t at = entry_at_or_after(i);
        return at < size() && particle[at] == i ? at : size();
    }
};

struct SimulationState {
    EngineSettings settings;
    DieWalls walls;
    Particles particles;
    PairContacts pairs;
    std::array<WallContacts, wall_count> wall;
    // Positions at the last neighbour-list rebuild: the next rebuild is due when a sphere has
    // moved half the skin from here, so a continued run must rebuild when the original would.
    std::vector<Vec3> position_at_rebuild;
    std::vector<double> stability_ratio;  // m_i / Σ_c k_c of the last force evaluation
    std::array<double, wall_count> wall_force{};  // of the last force evaluation: the punch work's trapezoid
    double time = 0.0, punch_work = 0.0;
    long steps = 0, rebuilds = 0, contact_evaluations = 0;
};

}  // namespace granpress::dem
