#include "granpress/io/dem_state_codec.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace granpress::io {
namespace {

// Reminders, not portability checks (granpress builds on 64-bit Linux): a changed size means a
// field was added or removed. Encode it below and raise checkpoint_format_version.
static_assert(sizeof(Vec3) == 24);
static_assert(sizeof(dem::ContactHistory) == 80);
static_assert(sizeof(dem::EngineSettings) == 80);
static_assert(sizeof(dem::DieWalls) == 40);
static_assert(sizeof(dem::Particles) == 8 * 24);
static_assert(sizeof(dem::PairContacts) == 8 * 24);
static_assert(sizeof(dem::PairForces) == 80);
static_assert(sizeof(dem::WallContacts) == 4 * 24);
static_assert(sizeof(dem::SimulationState) == 80 + 40 + 8 * 24 + 8 * 24 + 3 * 4 * 24 + 2 * 24 + 3 * 8 + 5 * 8);

void put_regimes(ByteWriter& w, const std::vector<contact::Regime>& v) {
    put_seq(w, v, [](ByteWriter& o, contact::Regime g) { o.u8(static_cast<std::uint8_t>(g)); });
}
void get_regimes(ByteReader& r, std::vector<contact::Regime>& v) {
    get_seq(r, v, 1, [](ByteReader& i) { return get_enum<contact::Regime>(i, 5, "contact regime"); });
}

// ---- contact histories ----
void put_history(ByteWriter& w, const dem::ContactHistory& h) {
    w.f64(h.normal.max_overlap);
    w.f64(h.normal.branch.unloading_radius);
    w.f64(h.normal.branch.plastic_overlap);
    put_vec3(w, h.tangential.force);
    w.f64(h.tangential.stiffness);
    put_vec3(w, h.rolling.torque);
}
dem::ContactHistory get_history(ByteReader& r) {
    dem::ContactHistory h;
    h.normal.max_overlap = r.f64();
    h.normal.branch.unloading_radius = r.f64();
    h.normal.branch.plastic_overlap = r.f64();
    h.tangential.force = get_vec3(r);
    h.tangential.stiffness = r.f64();
    h.rolling.torque = get_vec3(r);
    return h;
}
void put_histories(ByteWriter& w, const std::vector<dem::ContactHistory>& v) { put_seq(w, v, put_history); }
void get_histories(ByteReader& r, std::vector<dem::ContactHistory>& v) { get_seq(r, v, 80, get_history); }

void put_pair_forces(ByteWriter& w, const dem::PairForces& f) {
    put_vec3(w, f.on_first);
    put_vec3(w, f.torque[0]);
    put_vec3(w, f.torque[1]);
    w.f64(f.bound_stiffness);
}
dem::PairForces get_pair_forces(ByteReader& r) {
    dem::PairForces f;
    f.on_first = get_vec3(r);
    f.torque[0] = get_vec3(r);
    f.torque[1] = get_vec3(r);
    f.bound_stiffness = r.f64();
    return f;
}

// ---- engine ----
void put_settings(ByteWriter& w, const dem::EngineSettings& s) {
    w.f64(s.time_step);
    w.f64(s.density_scaling);
    put_vec3(w, s.gravity);
    w.f64(s.damping_ratio);
    w.f64(s.skin);
    w.u8(static_cast<std::uint8_t>(s.normal_model));
    w.boolean(s.check_stability);
    w.i64(s.rebuild_every);
    w.i64(s.parallel_threshold);
}
void get_settings(ByteReader& r, dem::EngineSettings& s) {
    s.time_step = r.f64();
    s.density_scaling = r.f64();
    s.gravity = get_vec3(r);
    s.damping_ratio = r.f64();
    s.skin = r.f64();
    s.normal_model = get_enum<NormalModel>(r, 3, "normal model");
    s.check_stability = r.boolean();
    s.rebuild_every = r.i64();
    s.parallel_threshold = r.i64();
}

void put_particles(ByteWriter& w, const dem::Particles& p) {
    for (const auto* v : {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque}) put_vec3s(w, *v);
    for (const auto* v : {&p.radius, &p.mass, &p.inertia}) put_doubles(w, *v);
}
void get_particles(ByteReader& r, dem::Particles& p) {
    for (auto* v : {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque}) get_vec3s(r, *v);
    for (auto* v : {&p.radius, &p.mass, &p.inertia}) get_doubles(r, *v);
}

void put_pairs(ByteWriter& w, const dem::PairContacts& c) {
    put_indices(w, c.first);
    put_indices(w, c.second);
    put_histories(w, c.history);
    put_seq(w, c.forces, put_pair_forces);
    put_doubles(w, c.normal_force);
    put_regimes(w, c.regime);
    put_indices(w, c.particle_offset);
    put_indices(w, c.particle_entry);
}
void get_pairs(ByteReader& r, dem::PairContacts& c) {
    get_indices(r, c.first);
    get_indices(r, c.second);
    get_histories(r, c.history);
    get_seq(r, c.forces, 80, get_pair_forces);
    get_doubles(r, c.normal_force);
    get_regimes(r, c.regime);
    get_indices(r, c.particle_offset);
    get_indices(r, c.particle_entry);
}

// A wall's contacts are written per particle, as format 3 has always had them: a particle off the
// wall's list as a contact that never was (an empty history, no force, apart).
void put_wall_contacts(ByteWriter& w, const dem::WallContacts& c, std::size_t particle_count) {
    std::vector<dem::ContactHistory> history(particle_count);
    std::vector<double> normal_force(particle_count, 0.0);
    std::vector<contact::Regime> regime(particle_count, contact::Regime::separated);
    for (std::size_t k = 0; k < c.size(); ++k) {
        history[c.particle[k]] = c.history[k];
        normal_force[c.particle[k]] = c.normal_force[k];
        regime[c.particle[k]] = c.regime[k];
    }
    put_histories(w, history);
    put_doubles(w, normal_force);
    put_regimes(w, regime);
}
// Read per particle; the particles with anything but a contact that never was are listed (the
// engine adds the ones near the wall: Simulation's constructor from a state).
void get_wall_contacts(ByteReader& r, dem::WallContacts& c, std::size_t particle_count) {
    std::vector<dem::ContactHistory> history;
    std::vector<double> normal_force;
    std::vector<contact::Regime> regime;
    get_histories(r, history);
    get_doubles(r, normal_force);
    get_regimes(r, regime);
    if (history.size() != particle_count || normal_force.size() != particle_count || regime.size() != particle_count)
        r.fail(fmt::format("a wall's contacts have {}, {} and {} entries, expected {}", history.size(),
                           normal_force.size(), regime.size(), particle_count));
    const dem::ContactHistory never{};
    c = {};
    for (std::size_t i = 0; i < particle_count; ++i) {
        const bool none = std::memcmp(&history[i], &never, sizeof never) == 0 &&
                          std::bit_cast<std::uint64_t>(normal_force[i]) == 0 && regime[i] == contact::Regime::separated;
        if (none) continue;
        c.particle.push_back(static_cast<std::uint32_t>(i));
        c.history.push_back(history[i]);
        c.normal_force.push_back(normal_force[i]);
        c.regime.push_back(regime[i]);
    }
}

// A state whose sizes or indices disagree would index past its arrays in the next step.
void check_consistent(const ByteReader& r, const dem::SimulationState& s) {
    const std::size_t n = s.particles.size();
    auto same = [&](std::size_t size, std::size_t expected, const char* what) {
        if (size != expected) r.fail(fmt::format("{} has {} entries, expected {}", what, size, expected));
    };
    const auto& p = s.particles;
    for (const auto* v : {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque})
        same(v->size(), n, "a particle array");
    same(p.mass.size(), n, "particle masses");
    same(p.inertia.size(), n, "particle inertias");
    same(s.position_at_rebuild.size(), n, "the Verlet reference positions");
    same(s.stability_ratio.size(), n, "the stability ratios");
    const auto& c = s.pairs;
    const std::size_t m = c.first.size();
    same(c.second.size(), m, "the pair store's second particles");
    same(c.history.size(), m, "the pair store's histories");
    same(c.forces.size(), m, "the pair forces");
    same(c.normal_force.size(), m, "the pair normal forces");
    same(c.regime.size(), m, "the pair regimes");
    same(c.particle_offset.size(), n + 1, "the per-particle offsets");
    same(c.particle_entry.size(), 2 * m, "the per-particle contact lists");
    for (std::size_t k = 0; k < m; ++k) {
        if (!(c.first[k] < c.second[k] && c.second[k] < n)) r.fail(fmt::format("pair {} is not i < j < {}", k, n));
        // The rebuild's merge and its blocks per thread rely on the order; out of it, histories would
        // pass to the wrong pairs.
        if (k > 0 && !(std::pair{c.first[k - 1], c.second[k - 1]} < std::pair{c.first[k], c.second[k]}))
            r.fail(fmt::format("pair {} does not follow pair {} in increasing (i, j) order", k, k - 1));
    }
    for (std::size_t i = 0; i < n; ++i)
        if (c.particle_offset[i] > c.particle_offset[i + 1] || c.particle_offset[i + 1] > 2 * m)
            r.fail(fmt::format("the per-particle offsets are not increasing at particle {}", i));
    for (std::uint32_t e : c.particle_entry)
        if ((e >> 1) >= m) r.fail(fmt::format("a per-particle list names contact {} of {}", e >> 1, m));
}

}  // namespace

void put(ByteWriter& w, const dem::DieWalls& d) {
    for (bool on : d.enabled) w.boolean(on);
    w.f64(d.die_radius);
    w.f64(d.lower_z);
    w.f64(d.upper_z);
    w.f64(d.upper_velocity);
}

void get(ByteReader& r, dem::DieWalls& d) {
    for (bool& on : d.enabled) on = r.boolean();
    d.die_radius = r.f64();
    d.lower_z = r.f64();
    d.upper_z = r.f64();
    d.upper_velocity = r.f64();
}

void put(ByteWriter& w, const dem::SimulationState& s) {
    put_settings(w, s.settings);
    put(w, s.walls);
    put_particles(w, s.particles);
    put_pairs(w, s.pairs);
    for (const auto& c : s.wall) put_wall_contacts(w, c, s.particles.size());
    put_vec3s(w, s.position_at_rebuild);
    put_doubles(w, s.stability_ratio);
    for (double f : s.wall_force) w.f64(f);
    w.f64(s.time);
    w.f64(s.punch_work);
    w.i64(s.steps);
    w.i64(s.rebuilds);
    w.i64(s.contact_evaluations);
}

void get(ByteReader& r, dem::SimulationState& s) {
    get_settings(r, s.settings);
    get(r, s.walls);
    get_particles(r, s.particles);
    get_pairs(r, s.pairs);
    for (auto& c : s.wall) get_wall_contacts(r, c, s.particles.size());
    get_vec3s(r, s.position_at_rebuild);
    get_doubles(r, s.stability_ratio);
    for (double& f : s.wall_force) f = r.f64();
    s.time = r.f64();
    s.punch_work = r.f64();
    s.steps = r.i64();
    s.rebuilds = r.i64();
    s.contact_evaluations = r.i64();
    check_consistent(r, s);
    if (!(s.settings.time_step > 0.0)) r.fail("the time step is not positive");
}

}  // namespace granpress::io
