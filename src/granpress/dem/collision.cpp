#include "granpress/dem/collision.hpp"

#include <cmath>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/dem/impact_theory.hpp"
#include "granpress/dem/simulation.hpp"

namespace granpress::dem {

CollisionResult simulate_collision(const Material& material, const CollisionSpec& spec) {
    const double R = spec.radius;
    const contact::PairProperties pair = spec.against_wall ? contact::particle_flat_wall(material, R)
                                                           : contact::particle_pair(material, R, material, R);
    // The Hertz duration at this speed sets the scale of the step (plastic impacts are shorter).
    const ImpactTheory hertz = impact_theory(pair, NormalModel::hertz, spec.speed);
    EngineSettings settings;
    settings.time_step = hertz.contact_duration / spec.steps_per_contact;
    settings.gravity = {};
    settings.damping_ratio = 0.0;
    settings.skin = 0.1 * R;
    settings.normal_model = spec.model;
    DieWalls walls;
    walls.enabled = {false, spec.against_wall, false};
    walls.die_radius = 1.0;
    Particles particles;
    // Touching at t = 0, approaching along z.
    if (spec.against_wall) {
        particles.add({0.0, 0.0, R}, R, material.true_density);
        particles.velocity[0] = {0.0, 0.0, -spec.speed};
    } else {
        particles.add({0.0, 0.0, -R}, R, material.true_density);
        particles.add({0.0, 0.0, R}, R, material.true_density);
        particles.velocity[0] = {0.0, 0.0, 0.5 * spec.speed};
        particles.velocity[1] = {0.0, 0.0, -0.5 * spec.speed};
    }
    Simulation sim(material, settings, walls, particles);
    const contact::NormalLaw law = contact::make_normal_law(pair, spec.model);

    auto momentum = [&] {
        double p = 0.0;
        for (std::size_t i = 0; i < sim.particles().size(); ++i) p += sim.particles().mass[i] * sim.particles().velocity[i].z;
        return p;
    };
    auto overlap_now = [&] {
        return spec.against_wall ? sim.wall_overlap(Wall::lower_punch, 0) : sim.pair_overlap(0);
    };
    auto history_now = [&] {
        return spec.against_wall ? sim.wall_history(Wall::lower_punch, 0) : sim.pairs().history[0];
    };
    auto force_now = [&] {
        return spec.against_wall ? sim.wall_normal_force(Wall::lower_punch, 0) : sim.pairs().normal_force[0];
    };
    CollisionResult out;
    out.time_step = settings.time_step;
    out.momentum_before = momentum();
    const long max_steps = 1000L * spec.steps_per_contact;
    double previous_overlap = 0.0;
    bool touched = false;
    for (long s = 0; s < max_steps; ++s) {
        sim.step();
        const double overlap = overlap_now();
        const double force = force_now();
        if (force > 0.0) {
            touched = true;
            previous_overlap = overlap;
            continue;
        }
        if (!touched) continue;
        // The force vanished during this step: the surfaces parted where δ passed δp.
        const double touching = contact::touching_overlap(law, history_now().normal);
        const double fraction = (previous_overlap - touching) / (previous_overlap - overlap);
        out.contact_duration = sim.time() - settings.time_step * (1.0 - fraction);
        out.max_overlap = history_now().normal.max_overlap;
        out.steps = sim.step_count();
        const auto& v = sim.particles().velocity;
        const double separation = spec.against_wall ? v[0].z : v[1].z - v[0].z;
        out.restitution = separation / spec.speed;
        out.momentum_after = momentum();
        return out;
    }
    throw NumericalError(fmt::format("collision did not end within {} steps", max_steps));
}

}  // namespace granpress::dem
