#pragma once
// The DEM engine's state and its step (DESIGN 1.7): spheres, the die, the contact store, and
// velocity Verlet with rotations. Forces are computed per contact in parallel and summed per
// particle in one fixed order, so a run is bitwise the same for any thread count. No I/O.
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

// Contact quantities of one sphere against one wall, per particle.
struct WallContacts {
    std::vector<ContactHistory> history;
    std::vector<Vec3> force;            // on the particle
    std::vector<double> normal_force;   // pushes particle and wall apart
    std::vector<double> overlap, elastic_energy;
    std::vector<contact::Regime> regime;
};

class Simulation {
public:
    Simulation(const Material& material, const EngineSettings& settings, const DieWalls& walls, Particles particles);

    // One velocity-Verlet step; throws NumericalError when the stability bound is violated.
    void step();
    // Forces of the current configuration (also done by the constructor and by step()).
    void compute_forces();
    void rebuild_neighbours();

    Particles& particles() { return particles_; }
    const Particles& particles() const { return particles_; }
    DieWalls& walls() { return walls_; }
    const DieWalls& walls() const { return walls_; }
    const PairContacts& pairs() const { return pairs_; }
    const WallContacts& wall_contacts(Wall w) const { return wall_[static_cast<int>(w)]; }
    const Material& material() const { return material_; }
    const EngineSettings& settings() const { return settings_; }
    EngineSettings& settings() { return settings_; }

    double time() const { return time_; }
    long step_count() const { return steps_; }
    long rebuild_count() const { return rebuilds_; }
    long contact_evaluations() const { return contact_evaluations_; }

    // Sum of the normal forces the particles exert on a wall, N (compression positive).
    double wall_force(Wall w) const { return wall_force_[static_cast<int>(w)]; }
    // Work done by the upper punch on the bed since the start, J.
    double punch_work() const { return punch_work_; }
    // min_i 0.35 √(m_i / Σ_c (kn + 3.5 kt)) of the last force evaluation (∞ without contacts).
    double stable_time_step() const;

    // Heap memory held by the particles, walls and contact store, bytes.
    std::size_t memory_bytes() const;

    double kinetic_energy() const;       // translational + rotational, with the scaled masses
    double elastic_energy() const;       // recoverable energy in every contact spring
    double gravitational_energy() const; // −Σ m g·x

private:
    void evaluate_pairs();
    void sum_particle_forces();
    void check_stability() const;

    Material material_;
    EngineSettings settings_;
    DieWalls walls_;
    Particles particles_;
    PairContacts pairs_;
    std::array<WallContacts, wall_count> wall_;
    std::vector<Vec3> position_at_rebuild_;
    std::vector<double> stability_ratio_;  // m_i / Σ_c k_c
    std::array<double, wall_count> wall_force_{};
    double time_ = 0.0, punch_work_ = 0.0;
    long steps_ = 0, rebuilds_ = 0, contact_evaluations_ = 0;
};

}  // namespace granpress::dem
