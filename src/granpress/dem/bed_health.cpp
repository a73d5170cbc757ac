#include "granpress/dem/bed_health.hpp"

#include <algorithm>
#include <cmath>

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
    const PairContacts& c = sim.pairs();
    for (std::size_t k = 0; k < c.size(); ++k) {
        const std::uint32_t i = c.first[k], j = c.second[k];
        const double smaller = std::min(p.radius[i], p.radius[j]);
        const double overlap = sim.pair_overlap(k);
        if (overlap > smaller)
            throw NumericalError(fmt::format(
                "diverged {}: particles {} and {} overlap by {:.4g} m, more than the smaller radius {:.4g} m (the "
                "spheres passed through each other); {}, or lower the punch speed",
                where(), i, j, overlap, smaller, smaller_step));
    }
    for (int w = 0; w < wall_count; ++w) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double overlap = sim.wall_overlap(static_cast<Wall>(w), i);
            if (overlap > p.radius[i])
                throw NumericalError(fmt::format("diverged {}: particle {} overlaps a wall by {:.4g} m, more than its "
                                                 "radius {:.4g} m; {}, or lower the punch speed",
                                                 where(), i, overlap, p.radius[i], smaller_step));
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
