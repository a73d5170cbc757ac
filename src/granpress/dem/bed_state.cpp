#include "granpress/dem/bed_state.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace granpress::dem {

BedState measure_bed(const Simulation& sim) {
    BedState s;
    const auto& p = sim.particles();
    const auto& w = sim.walls();
    const std::size_t n = p.size();
    s.time = sim.time();
    s.punch_position = w.upper_z;
    s.bed_height = w.upper_z - w.lower_z;
    const double area = w.area();
    s.relative_density = p.solid_volume() / (area * s.bed_height);
    s.upper_punch_pressure = sim.wall_force(Wall::upper_punch) / area;
    s.lower_punch_pressure = sim.wall_force(Wall::lower_punch) / area;
    s.die_wall_pressure = sim.wall_force(Wall::die) / (2.0 * std::numbers::pi * w.die_radius * s.bed_height);
    const PairContacts& c = sim.pairs();
    std::vector<int> count(n, 0);
    long elastic = 0, plastic = 0, unloading = 0, capped = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (!(c.normal_force[k] > 0.0)) continue;
        ++count[c.first[k]];
        ++count[c.second[k]];
        ++s.contacts;
        switch (c.regime[k]) {
        case contact::Regime::elastic: ++elastic; break;
        case contact::Regime::plastic: ++plastic; break;
        case contact::Regime::unloading: ++unloading; break;
        case contact::Regime::capped: ++capped; break;
        default: break;
        }
    }
    long n0 = 0, n1 = 0;
    for (int k : count) {
        n0 += k == 0;
        n1 += k == 1;
    }
    s.coordination_number = n ? 2.0 * static_cast<double>(s.contacts) / static_cast<double>(n) : 0.0;
    const double active = static_cast<double>(n) - static_cast<double>(n0 + n1);
    s.mechanical_coordination_number = active > 0 ? (2.0 * static_cast<double>(s.contacts) - static_cast<double>(n1)) / active : 0.0;
    if (s.contacts) {
        const double total = static_cast<double>(s.contacts);
        s.fraction_elastic = static_cast<double>(elastic) / total;
        s.fraction_plastic = static_cast<double>(plastic) / total;
        s.fraction_unloading = static_cast<double>(unloading) / total;
        s.fraction_capped = static_cast<double>(capped) / total;
    }
    s.kinetic_energy = sim.kinetic_energy();
    s.elastic_energy = sim.elastic_energy();
    return s;
}

double inertial_number(const Simulation& sim, const BedState& s, double mean_diameter) {
    if (!(s.upper_punch_pressure > 0.0)) return std::numeric_limits<double>::infinity();
    const double rate = std::abs(sim.walls().upper_velocity) / s.bed_height;
    const double density = sim.settings().density_scaling * sim.material().true_density;
    return rate * mean_diameter * std::sqrt(density / s.upper_punch_pressure);
}

}  // namespace granpress::dem
