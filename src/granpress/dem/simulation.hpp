#pragma once
// The DEM engine's state and its step (DESIGN 1.7): spheres, the die, the contact store, and
// velocity Verlet with rotations. Forces are computed per contact in parallel and summed per
// particle in one fixed order, so a run is bitwise the same for any thread count. No I/O.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granpress/contact/same_material_pairs.hpp"
#include "granpress/dem/simulation_state.hpp"
#include "granpress/dem/thread_balance.hpp"

namespace granpress::dem {

class Simulation {
public:
    Simulation(const Material& material, const EngineSettings& settings, const DieWalls& walls, Particles particles);
    // Continues a state taken from another Simulation of the same material (a checkpoint):
    // no rebuild and no force evaluation, so the next step() is the one the original would take.
    Simulation(const Material& material, SimulationState state);

    // One velocity-Verlet step; throws NumericalError when the stability bound is violated.
    void step();
    // Forces of the current configuration (also done by the constructor and by step()).
    void compute_forces();
    void rebuild_neighbours();

    Particles& particles() { return s_.particles; }
    const Particles& particles() const { return s_.particles; }
    DieWalls& walls() { return s_.walls; }
    const DieWalls& walls() const { return s_.walls; }
    const PairContacts& pairs() const { return s_.pairs; }
    const WallContacts& wall_contacts(Wall w) const { return s_.wall[static_cast<int>(w)]; }
    const Material& material() const { return material_; }
    // The whole state, for checkpoints (see SimulationState).
    const SimulationState& state() const { return s_; }
    const EngineSettings& settings() const { return s_.settings; }
    EngineSettings& settings() { return s_.settings; }

    double time() const { return s_.time; }
    long step_count() const { return s_.steps; }
    long rebuild_count() const { return s_.rebuilds; }
    long contact_evaluations() const { return s_.contact_evaluations; }

    // Sum of the normal forces the particles exert on a wall, N (compression positive).
    double wall_force(Wall w) const { return s_.wall_force[static_cast<int>(w)]; }
    // Of the last force evaluation, bit for bit what the engine used (the positions have not moved
    // since): the overlap R_i + R_j − |x_j − x_i| of candidate pair k (negative when apart) ...
    double pair_overlap(std::size_t k) const;
    // ... a particle's overlap with a wall (0 when the wall is off) and the force that wall's
    // contact exerts on it (zero when apart).
    double wall_overlap(Wall w, std::size_t particle) const;
    Vec3 wall_contact_force(Wall w, std::size_t particle) const;
    // A particle's contact with a wall as the last force evaluation left it: its history (empty
    // when it has none) and normal force (0 when apart).
    ContactHistory wall_history(Wall w, std::size_t particle) const;
    double wall_normal_force(Wall w, std::size_t particle) const;
    // Work done by the upper punch on the bed since the start, J.
    double punch_work() const { return s_.punch_work; }
    // min_i 0.35 √(m_i / Σ_c (kn + 3.5 kt)) of the last force evaluation (∞ without contacts).
    double stable_time_step() const;

    // Heap memory held by the particles, walls and contact store, bytes.
    std::size_t memory_bytes() const;

    double kinetic_energy() const;       // translational + rotational, with the scaled masses
    double elastic_energy() const;       // recoverable energy in every contact spring
    double gravitational_energy() const; // −Σ m g·x

private:
    bool threaded() const;  // split the loops between the OpenMP threads
    // A granule of `radius` against `wall`: the flat punches or the concave die wall (DESIGN 1.1).
    template <class Real>
    [[gnu::always_inline]] contact::BasicPairProperties<Real> wall_pair(Wall wall, const Real& radius) const {
        return wall == Wall::die ? wall_pairs_.die(radius, s_.walls.die_radius) : wall_pairs_.flat(radius);
    }
    // The history fields the laws of this run read.
    HistoryFields history_fields() const;
    void evaluate_pairs(long& evaluations);
    template <class Real>
    long evaluate_pair_block(std::size_t first_pair);
    // The entries [begin, end) of a wall's list: their contacts, and what each adds to its particle.
    long evaluate_wall_entries(Wall wall, std::size_t begin, std::size_t end);
    template <class Real>
    long evaluate_wall_block(Wall wall, std::size_t first_entry);
    void sum_particle_forces(bool kick, long& evaluations, long& unstable);
    void sum_wall_forces();
    // Makes each wall's list again from the current positions and walls, keeping every history.
    void rebuild_wall_lists();
    // Whether the walls have changed since the lists were made by more than the lists allow.
    bool walls_moved() const;
    // The forces of the current positions (pairs, then each particle's sum and walls) and, with
    // `kick`, the second half kick; returns the lowest particle violating the stability bound
    // (the particle count if none).
    long force_pass(bool kick);
    [[noreturn]] void throw_unstable(std::size_t particle) const;

    Material material_;
    contact::SameMaterialPairs same_material_;  // the pair properties of material_ with material_
    contact::WallPairs wall_pairs_;             // ... and of material_ with a rigid wall
    SimulationState s_;
    // What each wall entry adds to its particle in the force pass under way (zero when apart):
    // written and read by one thread in sum_particle_forces, so not state.
    struct WallLoad {
        Vec3 force, torque;
        double bound_stiffness = 0.0;
    };
    std::array<std::vector<WallLoad>, wall_count> wall_loads_;
    // The walls when the wall lists were last made (not state: the lists are made again from any
    // state, and which particles they hold changes no result).
    DieWalls walls_at_lists_;
    // How the pair loop and the particle loop are split between the threads (not state: no result
    // depends on it).
    ThreadBalance pair_balance_, particle_balance_;
};

}  // namespace granpress::dem
