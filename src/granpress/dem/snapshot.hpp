#pragma once
// Observers of a bed (DESIGN 1.7): per-particle snapshots for VTU, per-contact records that let
// the effective medium's assumptions be checked contact by contact, and the cumulative
// neighbour count N(r) of a packing. Plain structs; io/ writes them.
#include <array>
#include <string>
#include <vector>

#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

struct ParticleSnapshot {
    double time = 0.0, relative_density = 0.0, upper_punch_pressure = 0.0;
    std::vector<Vec3> position, velocity;
    std::vector<double> radius;
    std::vector<int> coordination;           // sphere–sphere contacts with force
    std::vector<double> max_overlap_ratio;   // max over its contacts (walls included) of δ / R_i
    std::vector<std::array<double, 9>> stress;  // Love–Weber per particle, σ = −(1/V) Σ f ⊗ l: compression positive
};

ParticleSnapshot take_particle_snapshot(const Simulation& sim);

// The bed at the start of compaction, against which orientations and distances are reported.
struct ReferenceBed {
    std::vector<Vec3> position;
    DieWalls walls;
};

struct ContactRecord {
    long first = 0;
    long second = 0;      // particle id, or −1 when `wall` names the second body
    std::string wall;     // "" for a sphere pair
    double initial_cos = 0.0;       // |cos θ0| of the line of centres (wall: of its normal) to the axis
    double current_cos = 0.0;
    double initial_distance = 0.0;  // centre distance in the reference bed (wall: centre to wall surface)
    double overlap = 0.0, max_overlap = 0.0;
    double normal_force = 0.0, tangential_force = 0.0;
    contact::Regime regime = contact::Regime::separated;
};

// Every contact that carries a force or still holds a history.
std::vector<ContactRecord> contact_records(const Simulation& sim, const ReferenceBed& reference);

// N(r): mean number of neighbours per sphere with centre distance ≤ ratio · (R_i + R_j)
// (r/2R for equal spheres), over all spheres and over those at least one largest diameter
// from every wall (the wall layers have fewer neighbours).
struct NeighbourCount {
    std::vector<double> distance_ratio, all, interior;
    long interior_particles = 0;
};

NeighbourCount neighbour_count(const Particles& p, const DieWalls& walls, const std::vector<double>& ratios);

}  // namespace granpress::dem
