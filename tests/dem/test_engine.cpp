// DEM engine checks with exact answers (issue 4): conservation laws, friction on a wall,
// reproducibility across thread counts and neighbour-list rebuild frequencies.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "granpress/core/error.hpp"
#include "granpress/dem/die_compaction.hpp"
#include "granpress/dem/filling.hpp"
#include "granpress/dem/simulation.hpp"
#include "granpress/dem/time_step.hpp"
#include "colliding_cloud.hpp"
#include "on_threads.hpp"
#include "same_particles.hpp"
#include "test_material.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

Material frictionless_monodisperse(double diameter) {
    Material m = test::mcc();
    m.sliding_friction = m.wall_friction = m.rolling_friction = 0.0;
    m.size = SizeDistribution{};
    m.size.diameter = diameter;
    return m;
}

Vec3 total_momentum(const Particles& p) {
    Vec3 sum;
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i];
    return sum;
}

Vec3 total_angular_momentum(const Particles& p) {
    Vec3 sum;
    for (std::size_t i = 0; i < p.size(); ++i)
        sum += p.mass[i] * cross(p.position[i], p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
    return sum;
}

// A small, fast die run (≈ 150 granules to 20 MPa) for the reproducibility checks.
DieRunInput small_run() {
    DieRunInput in;
    in.material = test::mcc();
    in.die.diameter = 2.5e-3;
    in.fill.particle_count = 150;
    in.protocol.target_pressure = 20e6;
    in.protocol.punch_speed = 0.05;
    in.protocol.unload = true;
    in.settings.seed = 7;
    in.settings.time_step_factor = 0.02;
    in.settings.density_scaling = 1e4;
    in.settings.damping_ratio = 0.05;
    in.settings.curve_samples = 200;
    return in;
}

std::vector<CurveRow> run_curve(const DieRunInput& in) {
    std::vector<CurveRow> rows;
    DieObservers obs;
    obs.on_sample = [&](const CurveRow& r) { rows.push_back(r); };
    run_die_compaction(in, obs);
    return rows;
}

bool same_bits(const std::vector<CurveRow>& a, const std::vector<CurveRow>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const BedState &x = a[k].bed, &y = b[k].bed;
        if (x.time != y.time || x.punch_position != y.punch_position || x.upper_punch_pressure != y.upper_punch_pressure ||
            x.lower_punch_pressure != y.lower_punch_pressure || x.die_wall_pressure != y.die_wall_pressure ||
            x.contacts != y.contacts || x.kinetic_energy != y.kinetic_energy || x.elastic_energy != y.elastic_energy ||
            a[k].phase != b[k].phase)
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("free collisions conserve linear and angular momentum to round-off", "[dem][engine]") {
    Material m = test::mcc();  // friction, rolling resistance and plasticity all on
    std::mt19937_64 rng(3);
    Particles p = insert_spheres(m, 1.5e-3, 40, m.true_density, 0.3, rng);
    std::normal_distribution<double> gauss(0.0, 0.5);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.velocity[i] = {gauss(rng), gauss(rng), gauss(rng)};
        p.angular_velocity[i] = {1e3 * gauss(rng), 1e3 * gauss(rng), 1e3 * gauss(rng)};
    }
    EngineSettings es;
    es.time_step = 0.05 * rayleigh_time(m, 100e-6, 1.0);
    es.gravity = {};
    es.skin = 20e-6;
    DieWalls walls;
    walls.enabled = {false, false, false};
    walls.die_radius = 1.0;
    Simulation sim(m, es, walls, p);
    const Vec3 p0 = total_momentum(sim.particles()), l0 = total_angular_momentum(sim.particles());
    double scale_p = 0.0, scale_l = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        scale_p += p.mass[i] * norm(p.velocity[i]);
        scale_l += p.mass[i] * norm(p.position[i]) * norm(p.velocity[i]) + p.inertia[i] * norm(p.angular_velocity[i]);
    }
    long touching_steps = 0;
    for (int s = 0; s < 20000; ++s) {
        sim.step();
        for (double f : sim.pairs().normal_force) touching_steps += f > 0.0;
    }
    REQUIRE(touching_steps > 100);  // there were collisions
    CHECK(norm(total_momentum(sim.particles()) - p0) < 1e-13 * scale_p);
    CHECK(norm(total_angular_momentum(sim.particles()) - l0) < 1e-12 * scale_l);
}

TEST_CASE("an undamped frictionless elastic bed conserves energy", "[dem][engine]") {
    const Material m = frictionless_monodisperse(400e-6);
    std::mt19937_64 rng(11);
    const double die_radius = 1.5e-3, scaling = 100.0;
    Particles p = insert_spheres(m, die_radius, 120, scaling * m.true_density, 0.25, rng);
    EngineSettings es;
    es.time_step = 0.02 * rayleigh_time(m, 200e-6, scaling);
    es.density_scaling = scaling;
    es.gravity = {};
    es.damping_ratio = 0.3;  // while preparing the bed only
    es.skin = 40e-6;
    es.normal_model = NormalModel::hertz;
    DieWalls walls;
    walls.die_radius = die_radius;
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z + p.radius[i]);
    walls.upper_z = top;
    Simulation sim(m, es, walls, p);
    // Press the gas of spheres into a bed at a few MPa, with damping.
    sim.walls().upper_velocity = -2.0;
    while (sim.wall_force(Wall::upper_punch) / sim.walls().area() < 5e6) sim.step();
    sim.walls().upper_velocity = 0.0;
    // Release: no damping; the bed rings with its stored elastic energy, walls fixed.
    sim.settings().damping_ratio = 0.0;
    sim.walls().upper_z -= 0.5e-6;  // a kick so that the bed is out of equilibrium
    sim.compute_forces();
    const double elastic0 = sim.elastic_energy();
    const double energy0 = sim.kinetic_energy() + elastic0;
    REQUIRE(elastic0 > 0.0);
    double worst = 0.0, kinetic_max = 0.0;
    for (int s = 0; s < 20000; ++s) {
        sim.step();
        const double e = sim.kinetic_energy() + sim.elastic_energy();
        worst = std::max(worst, std::abs(e - energy0));
        kinetic_max = std::max(kinetic_max, sim.kinetic_energy());
    }
    INFO("elastic energy " << elastic0 << " J, max kinetic " << kinetic_max << " J, worst |dE| " << worst << " J");
    CHECK(kinetic_max > 1e-3 * elastic0);  // it did move
    CHECK(worst < 1e-4 * elastic0);
}

TEST_CASE("a sphere sliding on a wall decelerates at mu g, then rolls at 5/7 of its speed", "[dem][engine]") {
    Material m = test::mcc();
    m.wall_friction = 0.3;
    m.rolling_friction = 0.0;
    const double radius = 200e-6, g = 9.81, v0 = 0.05;
    const double scaling = 100.0;  // density scaling: fewer steps, same kinematics (μg holds for any mass)
    const contact::PairProperties pair = contact::particle_flat_wall(m, radius);
    const double mass = scaling * contact::sphere_mass(m, radius);
    // Resting overlap: (4/3) E* √R δ^{3/2} = m g (elastic: far below yield).
    const double overlap = std::pow(mass * g / ((4.0 / 3.0) * pair.effective_modulus * std::sqrt(radius)), 2.0 / 3.0);
    Particles p;
    p.add({0.0, 0.0, radius - overlap}, radius, scaling * m.true_density);
    p.velocity[0] = {v0, 0.0, 0.0};
    EngineSettings es;
    es.density_scaling = scaling;
    es.time_step = 0.1 * rayleigh_time(m, radius, scaling);
    es.gravity = {0.0, 0.0, -g};
    es.skin = 20e-6;
    es.normal_model = NormalModel::hertz;
    DieWalls walls;
    walls.enabled = {false, true, false};
    walls.die_radius = 1.0;
    Simulation sim(m, es, walls, p);
    const double slip_time = (2.0 / 7.0) * v0 / (m.wall_friction * g);
    // Deceleration measured between 20 % and 80 % of the slip phase.
    while (sim.time() < 0.2 * slip_time) sim.step();
    const double t1 = sim.time(), u1 = sim.particles().velocity[0].x;
    while (sim.time() < 0.8 * slip_time) sim.step();
    const double t2 = sim.time(), u2 = sim.particles().velocity[0].x;
    const double deceleration = (u1 - u2) / (t2 - t1);
    CHECK(deceleration == Approx(m.wall_friction * g).epsilon(1e-3));
    while (sim.time() < 1.5 * slip_time) sim.step();
    CHECK(sim.particles().velocity[0].x == Approx(5.0 / 7.0 * v0).epsilon(2e-3));
}

// The walls list only the particles near them (issue 4: heap per particle); the lists must never
// hide a contact, also when a wall is moved from outside the engine between steps.
TEST_CASE("a wall lists only the particles near it and finds a punch moved onto a particle at once", "[dem][engine]") {
    Material m = test::mcc();
    m.rolling_friction = 0.0;
    const double radius = 200e-6, overlap = 2e-6;
    Particles p;
    p.add({0.0, 0.0, radius - overlap}, radius, m.true_density);  // resting on the lower punch
    p.add({0.0, 0.0, 10.0 * radius}, radius, m.true_density);     // in the middle of the die
    p.add({0.0, 0.0, 20.0 * radius}, radius, m.true_density);     // the top one
    EngineSettings es;
    es.time_step = 0.05 * rayleigh_time(m, radius, 1.0);
    es.gravity = {};
    es.skin = 0.2 * radius;
    es.normal_model = NormalModel::hertz;
    DieWalls walls;
    walls.die_radius = 10.0 * radius;
    walls.upper_z = 40.0 * radius;
    Simulation sim(m, es, walls, p);
    CHECK(sim.wall_contacts(Wall::die).size() == 0);
    REQUIRE(sim.wall_contacts(Wall::lower_punch).particle == std::vector<std::uint32_t>{0});
    CHECK(sim.wall_contacts(Wall::upper_punch).size() == 0);
    // Hertz against a rigid flat wall: F = (4/3) E* √R δ^{3/2}.
    const contact::PairProperties wall = contact::particle_flat_wall(m, radius);
    const double hertz = (4.0 / 3.0) * wall.effective_modulus * std::sqrt(radius) * overlap * std::sqrt(overlap);
    CHECK(sim.wall_force(Wall::lower_punch) == Approx(hertz).epsilon(1e-12));
    CHECK(sim.wall_normal_force(Wall::lower_punch, 0) == sim.wall_force(Wall::lower_punch));
    CHECK(sim.wall_normal_force(Wall::die, 1) == 0.0);
    CHECK(sim.wall_history(Wall::upper_punch, 2).empty());
    // The punch jumps down onto the top particle, far more than a skin, with no step in between.
    sim.walls().upper_z = 21.0 * radius - overlap;
    sim.compute_forces();
    CHECK(sim.wall_contacts(Wall::upper_punch).particle == std::vector<std::uint32_t>{2});
    CHECK(sim.wall_force(Wall::upper_punch) == Approx(hertz).epsilon(1e-12));
    // A wall switched off carries nothing; back on, the contact is there again.
    sim.walls().enabled[static_cast<int>(Wall::upper_punch)] = false;
    sim.compute_forces();
    CHECK(sim.wall_force(Wall::upper_punch) == 0.0);
    sim.walls().enabled[static_cast<int>(Wall::upper_punch)] = true;
    sim.compute_forces();
    CHECK(sim.wall_force(Wall::upper_punch) == Approx(hertz).epsilon(1e-12));
}

TEST_CASE("one and two threads give the same bed, bit for bit", "[dem][engine][threads]") {
    // A falling, colliding cloud in the die with friction, rolling and plasticity: every loop split
    // between the threads (parallel_threshold = 0), compared with one thread after 3000 steps.
    const Material& m = test::mcc();
    auto run = [&](int threads) {
        test::CollidingCloud c = test::colliding_cloud(5, 300, 0.3, 0.05);
        c.settings.parallel_threshold = 0;
        return test::on_threads(threads, [&] {
            Simulation sim(m, c.settings, c.walls, c.particles);
            for (int s = 0; s < 3000; ++s) sim.step();
            CHECK(sim.rebuild_count() > 1);  // the threaded neighbour search ran too
            return sim.particles();
        });
    };
    const Particles one = run(1), two = run(2), again = run(2);
    CHECK(test::same_particles(two, again));  // 2 threads, twice: the same bits
    CHECK(test::same_particles(one, two));    // fixed-order sums: 1 thread gives the same bits too
}

TEST_CASE("a die run on threads: 2 threads twice give the same bits, and 1 thread the same curve", "[dem][engine][threads][slow]") {
    // The small run is below the default parallel_threshold; 0 puts every loop of the step, the
    // force evaluation and the neighbour search on the threads (filling, loading, unloading).
    // Slow on a loaded 2-core machine (a barrier per half step): the engine-level case above is
    // the default-suite check.
    DieRunInput in = small_run();
    in.protocol.target_pressure = 5e6;  // short: barriers on a loaded 2-core machine are slow
    in.settings.parallel_threshold = 0;
    auto run_on = [&](int threads) { return test::on_threads(threads, [&] { return run_curve(in); }); };
    const auto two = run_on(2), again = run_on(2), one = run_on(1);
    REQUIRE(two.size() > 20);
    CHECK(same_bits(two, again));
    // The engine sums in one fixed order, so one thread gives the same bits too (round-off would
    // be allowed; none is needed).
    CHECK(same_bits(two, one));
}

TEST_CASE("rebuilding the neighbour list every step changes nothing", "[dem][engine][long]") {
    DieRunInput in = small_run();
    const auto lazy = run_curve(in);
    in.settings.rebuild_every = 1;
    const auto eager = run_curve(in);
    REQUIRE(lazy.size() > 50);
    CHECK(same_bits(lazy, eager));
    // A wider skin (fewer rebuilds, more candidates) also gives the same bits.
    in.settings.rebuild_every = 0;
    in.settings.skin_ratio = 0.4;
    CHECK(same_bits(lazy, run_curve(in)));
}

TEST_CASE("the filling is reproducible from its seed", "[dem][engine][long]") {
    DieRunInput in = small_run();
    in.protocol.target_pressure = 1e6;
    in.protocol.unload = false;
    DieObservers none;
    const DieRunResult a = run_die_compaction(in, none), b = run_die_compaction(in, none);
    REQUIRE(a.filled_bed.size() == 150);
    bool same = true;
    for (std::size_t i = 0; i < a.filled_bed.size(); ++i)
        same = same && a.filled_bed[i].position.x == b.filled_bed[i].position.x &&
               a.filled_bed[i].position.z == b.filled_bed[i].position.z && a.filled_bed[i].radius == b.filled_bed[i].radius;
    CHECK(same);
    in.settings.seed = 8;
    const DieRunResult c = run_die_compaction(in, none);
    CHECK(c.filled_bed[0].position.x != a.filled_bed[0].position.x);
    // A settled, random loose bed.
    CHECK(a.initial.relative_density > 0.4);
    CHECK(a.initial.relative_density < 0.7);
    CHECK(a.fill.kinetic_ratio < in.settings.fill.kinetic_ratio);
}

TEST_CASE("a time step above the per-particle bound stops with a message naming the particle", "[dem][engine]") {
    Material m = test::mcc();
    const double radius = 150e-6;
    Particles p;
    p.add({0.0, 0.0, -radius + 10e-6}, radius, m.true_density);  // pressed together, 20 um overlap
    p.add({0.0, 0.0, radius - 10e-6}, radius, m.true_density);
    EngineSettings es;
    es.gravity = {};
    es.skin = 10e-6;
    DieWalls walls;
    walls.enabled = {false, false, false};
    walls.die_radius = 1.0;
    es.time_step = 1e-9;
    Simulation probe(m, es, walls, p);
    const double bound = probe.stable_time_step();
    REQUIRE(std::isfinite(bound));
    es.time_step = 1.5 * bound;
    Simulation sim(m, es, walls, p);
    try {
        sim.step();
        FAIL("no NumericalError");
    } catch (const NumericalError& e) {
        const std::string what = e.what();
        CHECK(what.find("step 1") != std::string::npos);
        CHECK(what.find("particle 0") != std::string::npos);
        CHECK(what.find("safe time step") != std::string::npos);
    }
    es.time_step = 0.9 * bound;
    Simulation ok(m, es, walls, p);
    CHECK_NOTHROW(ok.step());
}
