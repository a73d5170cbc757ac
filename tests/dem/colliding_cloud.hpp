#pragma once
// A cloud of granules dropped into a 4 mm die with random velocities, under a moving punch: friction,
// rolling and plasticity all at work within a few thousand steps (the engine-level DEM tests).
#include <algorithm>
#include <cstdint>
#include <random>

#include "granpress/dem/filling.hpp"
#include "granpress/dem/simulation.hpp"
#include "granpress/dem/time_step.hpp"
#include "test_material.hpp"

namespace granpress::test {

struct CollidingCloud {
    dem::Particles particles;
    dem::EngineSettings settings;
    dem::DieWalls walls;
};

inline CollidingCloud colliding_cloud(std::uint64_t seed, long count, double insertion_fraction, double punch_speed) {
    const Material& m = mcc();
    std::mt19937_64 rng(seed);
    CollidingCloud c;
    c.particles = dem::insert_spheres(m, 2e-3, count, 1e4 * m.true_density, insertion_fraction, rng);
    std::normal_distribution<double> gauss(0.0, 0.05);
    for (auto& v : c.particles.velocity) v = {gauss(rng), gauss(rng), gauss(rng)};
    c.settings.time_step = 0.02 * dem::rayleigh_time(m, 100e-6, 1e4);
    c.settings.density_scaling = 1e4;
    c.settings.damping_ratio = 0.05;
    c.settings.skin = 20e-6;
    c.walls.die_radius = 2e-3;
    double top = 0.0;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        top = std::max(top, c.particles.position[i].z + c.particles.radius[i]);
    c.walls.upper_z = top;
    c.walls.upper_velocity = -punch_speed;
    return c;
}

}  // namespace granpress::test
