#include "granpress/dem/bed_health.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::dem {
namespace {
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

constexpr const char* smaller_step =
    "lower [dem] time_step_factor (or raise density_scaling) and check the card's moduli";
}  // namespace

double kinetic_noise_floor(const Simulation& sim, double gravity, double punch_speed) {
    const Particles& p = sim.particles();
    double floor = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        floor += 1e-3 * p.mass[i] * (gravity * 2.0 * p.radius[i] + punch_speed * punch_speed);
    return floor;
}

void check_bed_health(const Simulation& sim, double energy_supplied, double energy_floor) {
    const Particles& p = sim.particles();
    const auto where = [&] { return fmt::format("at step {} (t = {:.6g} s)", sim.step_count(), sim.time()); };
    for (std::size_t i = 0; i < p.size(); ++i) {
        const char* field = !finite(p.position[i])           ? "position"
                            : !finite(p.velocity[i])         ? "velocity"
                            : !finite(p.angular_velocity[i]) ? "angular velocity"
                            : !finite(p.force[i])            ? "force"
                            : !finite(p.torque[i])           ? "torque"
                                                             : nullptr;
        if (field)
            throw NumericalError(fmt::format("diverged {}: particle {} has a non-finite {}; {}", where(), i, field,
                                             smaller_step));
    }
    // An overlap beyond the radius has two causes, told apart by the energy of the approach: spheres
    // driven through each other by an unstable integration close at a speed whose kinetic energy
    // is comparable to the contact's work F·δ; a granule crushed quasi-statically in a load-bearing
    // column closes at the punch's pace, millions of times less. Either way no row is written: the
    // law has no meaning there.
    const auto overlap_failure = [&](const std::string& what, double overlap, double radius, double force,
                                     double approach_speed, double mass) {
        const double approach_energy = 0.5 * mass * approach_speed * approach_speed;
        if (!(force > 0.0) || approach_energy > 1e-3 * force * overlap)
            return NumericalError(fmt::format("diverged {}: {} by {:.4g} m, more than the radius {:.4g} m (the spheres "
                                              "passed through each other); {}, or lower the punch speed",
                                              where(), what, overlap, radius, smaller_step));
        const DieWalls& walls = sim.walls();
        // The likely cause, in the user's terms: the uncapped law lets a plastic contact be pressed
        // through at modest pressure whatever the bed; a thin bed (under 2.5 of its largest diameters)
        // rests on a few load-bearing columns.
        std::string cause;
        if (sim.settings().normal_model == NormalModel::thornton_ning)
            cause = " The law is the original Thornton–Ning law: a plastic contact never stiffens, so a granule can be "
                    "pressed through at modest pressure; the capped law (max_plastic_indentation_ratio, the seed "
                    "paper's modification) is what prevents it.";
        if (walls.is_on(Wall::upper_punch)) {
            const double largest = *std::max_element(p.radius.begin(), p.radius.end());
            const double height = walls.height() / (2.0 * largest);
            cause += height < 2.5 ? fmt::format(" The bed is {:.3g} largest granule diameters tall, so a few columns of "
                                                "granules carry the punch: use more granules (or a narrower die) for "
                                                "this size distribution, or a lower target pressure.", height)
                                  : fmt::format(" The bed is {:.3g} largest granule diameters tall.", height);
        }
        return NumericalError(fmt::format(
            "stopped {}: {} by {:.4g} m, more than the radius {:.4g} m: the granule is crushed, not diverged (it closes "
            "at {:.3g} m/s under a normal force of {:.4g} N, {:.3g} MPa on its cross-section), and the contact law "
            "has no meaning for overlaps beyond the radius.{}",
            where(), what, overlap, radius, std::abs(approach_speed), force,
            force / (std::numbers::pi * radius * radius) * 1e-6, cause));
    };
    const PairContacts& c = sim.pairs();
    for (std::size_t k = 0; k < c.size(); ++k) {
        const std::uint32_t i = c.first[k], j = c.second[k];
        const double smaller = std::min(p.radius[i], p.radius[j]);
        const double overlap = sim.pair_overlap(k);
        if (overlap > smaller) {
            const Vec3 normal = (p.position[j] - p.position[i]) * (1.0 / std::sqrt(norm2(p.position[j] - p.position[i])));
            const double mass = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
            throw overlap_failure(fmt::format("particles {} and {} overlap", i, j), overlap, smaller, c.normal_force[k],
                                  dot(p.velocity[i] - p.velocity[j], normal), mass);
        }
    }
    for (int w = 0; w < wall_count; ++w) {
        const Wall wall = static_cast<Wall>(w);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double overlap = sim.wall_overlap(wall, i);
            if (overlap > p.radius[i]) {
                const WallGeometry g = wall_geometry(sim.walls(), wall, p.position[i], p.radius[i]);
                throw overlap_failure(fmt::format("particle {} overlaps a wall", i), overlap, p.radius[i],
                                      sim.wall_normal_force(wall, i), dot(p.velocity[i] - g.wall_velocity, g.normal),
                                      p.mass[i]);
            }
        }
    }
    // Contacts store or dissipate energy, never create it: more kinetic energy than was supplied
    // (with a factor 2 for the integrator's O(dt²) fluctuation) means the integration is unstable.
    const double kinetic = sim.kinetic_energy();
    if (kinetic > 2.0 * std::max(energy_supplied, 0.0) + energy_floor)
        throw NumericalError(fmt::format("diverged {}: the kinetic energy {:.4g} J exceeds twice the energy supplied "
                                         "to the bed ({:.4g} J): the integration creates energy; {}",
                                         where(), kinetic, energy_supplied, smaller_step));
}

}  // namespace granpress::dem
