#include "granpress/dem/filling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <functional>
#include <numeric>
#include <unordered_map>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/dem/bed_health.hpp"

namespace granpress::dem {

Particles insert_spheres(const Material& m, double die_radius, long count, double density, double insertion_fraction,
                         std::mt19937_64& rng) {
    std::vector<double> radii;
    radii.reserve(static_cast<std::size_t>(count));
    double volume = 0.0, r_max = 0.0;
    for (long k = 0; k < count; ++k) {
        const double r = 0.5 * m.size.sample_diameter(rng);
        if (r >= die_radius) throw InputError(fmt::format("a granule of diameter {:.4g} m does not fit the die", 2 * r));
        radii.push_back(r);
        volume += (4.0 / 3.0) * std::numbers::pi * r * r * r;
        r_max = std::max(r_max, r);
    }
    // Largest first: the big spheres find room while the column is still empty.
    std::sort(radii.begin(), radii.end(), std::greater<>());
    const double area = std::numbers::pi * die_radius * die_radius;
    const double height = std::max(volume / (insertion_fraction * area), 4.0 * r_max);
    // Random sequential insertion with a hash grid of cells 2 r_max wide.
    const double cell = 2.0 * r_max;
    auto key = [&](long a, long b, long c) { return (a * 73856093L) ^ (b * 19349663L) ^ (c * 83492791L); };
    std::unordered_map<long, std::vector<std::uint32_t>> grid;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Vec3> placed_at;
    placed_at.reserve(radii.size());
    for (std::size_t k = 0; k < radii.size(); ++k) {
        const double r = radii[k];
        bool placed = false;
        for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
            // Uniform in the disc of radius Rd − r: r ∝ √u.
            const double rho = (die_radius - r) * std::sqrt(unit(rng)), phi = 2.0 * std::numbers::pi * unit(rng);
            const Vec3 x{rho * std::cos(phi), rho * std::sin(phi), r + (height - 2.0 * r) * unit(rng)};
            const long cx = std::lround(std::floor(x.x / cell)), cy = std::lround(std::floor(x.y / cell)),
                       cz = std::lround(std::floor(x.z / cell));
            bool free = true;
            for (long dz = -1; dz <= 1 && free; ++dz)
                for (long dy = -1; dy <= 1 && free; ++dy)
                    for (long dx = -1; dx <= 1 && free; ++dx) {
                        auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
                        if (it == grid.end()) continue;
                        for (std::uint32_t j : it->second) {
                            const double reach = r + radii[j];
                            if (norm2(placed_at[j] - x) < reach * reach) {
                                free = false;
                                break;
                            }
                        }
                    }
            if (!free) continue;
            grid[key(cx, cy, cz)].push_back(static_cast<std::uint32_t>(placed_at.size()));
            placed_at.push_back(x);
            placed = true;
        }
        if (!placed)
            throw NumericalError(fmt::format("filling: no free place for granule {} of {} after 10000 random tries; "
                                             "lower [dem] fill_insertion_fraction", k + 1, count));
    }
    // Numbered by cell layers (z, then y, then x), not in insertion order: neighbours then have
    // nearby indices, so the pair loop's gathers stay in cache and a thread's particles (a block of
    // indices) are mostly its own pairs' particles. Settling keeps the layers roughly in place.
    auto cell_of = [&](std::size_t k) {
        const Vec3& x = placed_at[k];
        return std::array<long, 3>{std::lround(std::floor(x.z / cell)), std::lround(std::floor(x.y / cell)),
                                   std::lround(std::floor(x.x / cell))};
    };
    std::vector<std::size_t> order(placed_at.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cell_of(a) < cell_of(b); });
    Particles p;
    for (const std::size_t k : order) p.add(placed_at[k], radii[k], density);
    return p;
}

double kinetic_ratio(const Simulation& sim, double gravity) {
    // Translational energy only: a sphere spinning about its contact normal feels no twisting
    // torque in these laws and would keep the ratio up for ever without moving the packing.
    double scale = 0.0, kinetic = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        scale += p.mass[i] * gravity * 2.0 * p.radius[i];
        kinetic += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    }
    return scale > 0.0 ? kinetic / scale : 0.0;
}

Settling begin_settling(const Simulation& sim, double gravity) {
    Settling s;
    double top = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        top = std::max(top, sim.particles().position[i].z + sim.particles().radius[i]);
    s.result.column_height = top;
    // Nothing can be settled before the highest sphere could have fallen to the floor.
    s.fall_time = std::sqrt(2.0 * top / gravity);
    s.start_time = sim.time();
    return s;
}

bool settle_step(Simulation& sim, Settling& s, const FillSettings& fill, double gravity,
                 const std::function<void(double)>& on_check) {
    const long check = 50;
    FillResult& out = s.result;
    sim.step();
    ++out.steps;
    if (out.steps % check) return false;
    // The spheres fall from rest: gravity can have given them at most their weight times the
    // column height (the springs start unloaded, the spheres inserted apart).
    double weight_times_height = 0.0;
    for (double m : sim.particles().mass) weight_times_height += m * gravity * out.column_height;
    check_bed_health(sim, weight_times_height, kinetic_noise_floor(sim, gravity, 0.0));
    const double elapsed = sim.time() - s.start_time;
    out.kinetic_ratio = kinetic_ratio(sim, gravity);
    if (on_check) on_check(out.kinetic_ratio);
    if (elapsed > s.fall_time && out.kinetic_ratio < fill.kinetic_ratio) {
        out.settle_time = sim.time() - s.start_time;
        return true;
    }
    if (elapsed > fill.max_time)
        throw NumericalError(fmt::format("filling did not settle within {:.3g} s (kinetic-energy ratio {:.3g}, "
                                         "wanted < {:.3g}): raise [dem] fill_damping_ratio or fill_max_time",
                                         fill.max_time, out.kinetic_ratio, fill.kinetic_ratio));
    return false;
}

FillResult settle(Simulation& sim, const FillSettings& fill, double gravity, const std::function<void(double)>& on_check) {
    Settling s = begin_settling(sim, gravity);
    while (!settle_step(sim, s, fill, gravity, on_check)) {}
    return s.result;
}

}  // namespace granpress::dem
