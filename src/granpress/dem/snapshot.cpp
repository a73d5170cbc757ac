#include "granpress/dem/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "granpress/dem/bed_state.hpp"
#include "granpress/dem/neighbour_grid.hpp"

namespace granpress::dem {
namespace {

void add_dyad(std::array<double, 9>& s, const Vec3& f, const Vec3& l, double scale) {
    const double fa[3] = {f.x, f.y, f.z}, la[3] = {l.x, l.y, l.z};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) s[3 * a + b] += scale * fa[a] * la[b];
}

Vec3 unit(const Vec3& d) { return d * (1.0 / norm(d)); }

}  // namespace

ParticleSnapshot take_particle_snapshot(const Simulation& sim) {
    const auto& p = sim.particles();
    const std::size_t n = p.size();
    ParticleSnapshot s;
    const BedState bed = measure_bed(sim);
    s.time = sim.time();
    s.relative_density = bed.relative_density;
    s.upper_punch_pressure = bed.upper_punch_pressure;
    s.position = p.position;
    s.velocity = p.velocity;
    s.radius = p.radius;
    s.coordination.assign(n, 0);
    s.max_overlap_ratio.assign(n, 0.0);
    s.stress.assign(n, {});
    std::vector<double> volume(n);
    for (std::size_t i = 0; i < n; ++i) volume[i] = (4.0 / 3.0) * std::numbers::pi * std::pow(p.radius[i], 3);
    const PairContacts& c = sim.pairs();
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (!(c.normal_force[k] > 0.0) && c.regime[k] == contact::Regime::separated) continue;
        const std::uint32_t i = c.first[k], j = c.second[k];
        const Vec3 normal = unit(p.position[j] - p.position[i]);
        const double overlap = sim.pair_overlap(k);
        if (c.normal_force[k] > 0.0) {
            ++s.coordination[i];
            ++s.coordination[j];
        }
        s.max_overlap_ratio[i] = std::max(s.max_overlap_ratio[i], overlap / p.radius[i]);
        s.max_overlap_ratio[j] = std::max(s.max_overlap_ratio[j], overlap / p.radius[j]);
        const Vec3 f = c.forces[k].on_first;
        add_dyad(s.stress[i], f, (p.radius[i] - 0.5 * overlap) * normal, -1.0 / volume[i]);
        add_dyad(s.stress[j], -f, -(p.radius[j] - 0.5 * overlap) * normal, -1.0 / volume[j]);
    }
    for (int wi = 0; wi < wall_count; ++wi) {
        const Wall wall = static_cast<Wall>(wi);
        if (!sim.walls().is_on(wall)) continue;
        const WallContacts& wc = sim.wall_contacts(wall);
        for (std::size_t k = 0; k < wc.size(); ++k) {
            if (!(wc.normal_force[k] > 0.0)) continue;
            const std::uint32_t i = wc.particle[k];
            const WallGeometry g = wall_geometry(sim.walls(), wall, p.position[i], p.radius[i]);
            s.max_overlap_ratio[i] = std::max(s.max_overlap_ratio[i], g.overlap / p.radius[i]);
            add_dyad(s.stress[i], sim.wall_contact_force(wall, i), (p.radius[i] - g.overlap) * g.normal, -1.0 / volume[i]);
        }
    }
    return s;
}

std::vector<ContactRecord> contact_records(const Simulation& sim, const ReferenceBed& reference) {
    std::vector<ContactRecord> out;
    const auto& p = sim.particles();
    const PairContacts& c = sim.pairs();
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (c.history[k].empty()) continue;
        const std::uint32_t i = c.first[k], j = c.second[k];
        ContactRecord r;
        r.first = i;
        r.second = j;
        const Vec3 d0 = reference.position[j] - reference.position[i];
        const Vec3 d = p.position[j] - p.position[i];
        r.initial_distance = norm(d0);
        r.initial_cos = std::abs(d0.z) / r.initial_distance;
        r.current_cos = std::abs(d.z) / norm(d);
        r.overlap = sim.pair_overlap(k);
        r.max_overlap = c.history[k].normal.max_overlap;
        r.normal_force = c.normal_force[k];
        const Vec3 n = d * (1.0 / norm(d));
        const Vec3 f = c.forces[k].on_first;
        r.tangential_force = norm(f - dot(f, n) * n);
        r.regime = c.regime[k];
        out.push_back(r);
    }
    for (int wi = 0; wi < wall_count; ++wi) {
        const Wall wall = static_cast<Wall>(wi);
        if (!sim.walls().is_on(wall)) continue;
        const WallContacts& wc = sim.wall_contacts(wall);
        for (std::size_t k = 0; k < wc.size(); ++k) {
            if (wc.history[k].empty()) continue;
            const std::uint32_t i = wc.particle[k];
            ContactRecord r;
            r.first = static_cast<long>(i);
            r.second = -1;
            r.wall = std::string(wall_name(wall));
            const WallGeometry g0 = wall_geometry(reference.walls, wall, reference.position[i], p.radius[i]);
            const WallGeometry g = wall_geometry(sim.walls(), wall, p.position[i], p.radius[i]);
            r.initial_distance = p.radius[i] - g0.overlap;
            r.initial_cos = std::abs(g0.normal.z);
            r.current_cos = std::abs(g.normal.z);
            r.overlap = g.overlap;
            r.max_overlap = wc.history[k].normal.max_overlap;
            r.normal_force = wc.normal_force[k];
            const Vec3 f = sim.wall_contact_force(wall, i);
            r.tangential_force = norm(f - dot(f, g.normal) * g.normal);
            r.regime = wc.regime[k];
            out.push_back(r);
        }
    }
    return out;
}

NeighbourCount neighbour_count(const Particles& p, const DieWalls& walls, const std::vector<double>& ratios) {
    NeighbourCount out;
    out.distance_ratio = ratios;
    out.all.assign(ratios.size(), 0.0);
    out.interior.assign(ratios.size(), 0.0);
    const std::size_t n = p.size();
    if (!n || ratios.empty()) return out;
    const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
    const double ratio_max = *std::max_element(ratios.begin(), ratios.end());
    std::vector<char> interior(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const double margin = 2.0 * r_max;  // one largest diameter: the layer the walls order
        const double r = std::hypot(p.position[i].x, p.position[i].y);
        interior[i] = r < walls.die_radius - margin && p.position[i].z > walls.lower_z + margin &&
                      p.position[i].z < walls.upper_z - margin;
        out.interior_particles += interior[i];
    }
    // Candidates out to the largest ratio: skin = (ratio − 1)(R_i + R_j) ≤ (ratio − 1) 2 r_max.
    const auto pairs = find_neighbour_pairs(p.position, p.radius, (ratio_max - 1.0) * 2.0 * r_max);
    for (const auto& [i, j] : pairs) {
        const double ratio = norm(p.position[j] - p.position[i]) / (p.radius[i] + p.radius[j]);
        for (std::size_t k = 0; k < ratios.size(); ++k) {
            if (ratio > ratios[k]) continue;
            out.all[k] += 2.0;
            if (interior[i]) out.interior[k] += 1.0;
            if (interior[j]) out.interior[k] += 1.0;
        }
    }
    for (std::size_t k = 0; k < ratios.size(); ++k) {
        out.all[k] /= static_cast<double>(n);
        if (out.interior_particles) out.interior[k] /= static_cast<double>(out.interior_particles);
    }
    return out;
}

}  // namespace granpress::dem
