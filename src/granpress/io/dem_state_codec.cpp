#include "granpress/io/dem_state_codec.hpp"

#include <fmt/format.h>

namespace granpress::io {
namespace {

// Reminders, not portability checks (granpress builds on 64-bit Linux): a changed size means a
// field was added or removed. Encode it below and raise checkpoint_format_version.
static_assert(sizeof(Vec3) == 24);
static_assert(sizeof(dem::ContactHistory) == 80);
static_assert(sizeof(dem::EngineSettings) == 80);
static_assert(sizeof(dem::DieWalls) == 40);
static_assert(sizeof(dem::BedState) == 128);
static_assert(sizeof(dem::FillResult) == 32);
static_assert(sizeof(dem::Settling) == 48);
static_assert(sizeof(dem::CurveRow) == 176);
static_assert(sizeof(dem::SphereSpec) == 32);
static_assert(sizeof(dem::ReferenceBed) == 64);
static_assert(sizeof(dem::NeighbourCount) == 80);
static_assert(sizeof(dem::Particles) == 8 * 24);
static_assert(sizeof(dem::PairContacts) == 13 * 24);
static_assert(sizeof(dem::WallContacts) == 6 * 24);
static_assert(sizeof(dem::SimulationState) == 80 + 40 + 8 * 24 + 13 * 24 + 3 * 6 * 24 + 2 * 24 + 3 * 8 + 5 * 8);
static_assert(sizeof(dem::DieRunResult) == 512);
static_assert(sizeof(dem::DieRunProgress) == 512 + 16 + 48 + 64 + 11 * 8 + 24);

// ---- sequences ----
template <class T, class Put> void put_seq(ByteWriter& w, const std::vector<T>& v, Put put_one) {
    w.count(v.size());
    for (const T& x : v) put_one(w, x);
}
template <class T, class Get> void get_seq(ByteReader& r, std::vector<T>& v, std::size_t min_bytes, Get get_one) {
    const std::size_t n = r.count(min_bytes);
    v.clear();
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(get_one(r));
}

void put_vec3(ByteWriter& w, const Vec3& v) {
    w.f64(v.x);
    w.f64(v.y);
    w.f64(v.z);
}
Vec3 get_vec3(ByteReader& r) {
    Vec3 v;
    v.x = r.f64();
    v.y = r.f64();
    v.z = r.f64();
    return v;
}
void put_f64(ByteWriter& w, double v) { w.f64(v); }
double get_f64(ByteReader& r) { return r.f64(); }
void put_u32(ByteWriter& w, std::uint32_t v) { w.u32(v); }
std::uint32_t get_u32(ByteReader& r) { return r.u32(); }
void put_string(ByteWriter& w, const std::string& s) { w.string(s); }
std::string get_string(ByteReader& r) { return r.string(); }

void put_vec3s(ByteWriter& w, const std::vector<Vec3>& v) { put_seq(w, v, put_vec3); }
void get_vec3s(ByteReader& r, std::vector<Vec3>& v) { get_seq(r, v, 24, get_vec3); }
void put_doubles(ByteWriter& w, const std::vector<double>& v) { put_seq(w, v, put_f64); }
void get_doubles(ByteReader& r, std::vector<double>& v) { get_seq(r, v, 8, get_f64); }
void put_indices(ByteWriter& w, const std::vector<std::uint32_t>& v) { put_seq(w, v, put_u32); }
void get_indices(ByteReader& r, std::vector<std::uint32_t>& v) { get_seq(r, v, 4, get_u32); }

// ---- enums, checked on the way in ----
template <class E> E get_enum(ByteReader& r, int count, const char* name) {
    const std::uint8_t v = r.u8();
    if (v >= count) r.fail(fmt::format("{} {} is not one of the {} known values", name, v, count));
    return static_cast<E>(v);
}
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

// ---- engine ----
void put_walls(ByteWriter& w, const dem::DieWalls& d) {
    for (bool on : d.enabled) w.boolean(on);
    w.f64(d.die_radius);
    w.f64(d.lower_z);
    w.f64(d.upper_z);
    w.f64(d.upper_velocity);
}
void get_walls(ByteReader& r, dem::DieWalls& d) {
    for (bool& on : d.enabled) on = r.boolean();
    d.die_radius = r.f64();
    d.lower_z = r.f64();
    d.upper_z = r.f64();
    d.upper_velocity = r.f64();
}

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
    for (const auto* v : {&c.force_on_first, &c.torque_on_first, &c.torque_on_second}) put_vec3s(w, *v);
    for (const auto* v : {&c.normal_force, &c.overlap, &c.bound_stiffness, &c.elastic_energy}) put_doubles(w, *v);
    put_regimes(w, c.regime);
    put_indices(w, c.particle_offset);
    put_indices(w, c.particle_entry);
}
void get_pairs(ByteReader& r, dem::PairContacts& c) {
    get_indices(r, c.first);
    get_indices(r, c.second);
    get_histories(r, c.history);
    for (auto* v : {&c.force_on_first, &c.torque_on_first, &c.torque_on_second}) get_vec3s(r, *v);
    for (auto* v : {&c.normal_force, &c.overlap, &c.bound_stiffness, &c.elastic_energy}) get_doubles(r, *v);
    get_regimes(r, c.regime);
    get_indices(r, c.particle_offset);
    get_indices(r, c.particle_entry);
}

void put_wall_contacts(ByteWriter& w, const dem::WallContacts& c) {
    put_histories(w, c.history);
    put_vec3s(w, c.force);
    for (const auto* v : {&c.normal_force, &c.overlap, &c.elastic_energy}) put_doubles(w, *v);
    put_regimes(w, c.regime);
}
void get_wall_contacts(ByteReader& r, dem::WallContacts& c) {
    get_histories(r, c.history);
    get_vec3s(r, c.force);
    for (auto* v : {&c.normal_force, &c.overlap, &c.elastic_energy}) get_doubles(r, *v);
    get_regimes(r, c.regime);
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
    for (const auto& w : s.wall) {
        same(w.history.size(), n, "a wall's histories");
        same(w.force.size(), n, "a wall's forces");
        for (const auto* v : {&w.normal_force, &w.overlap, &w.elastic_energy}) same(v->size(), n, "a wall's array");
        same(w.regime.size(), n, "a wall's regimes");
    }
    const auto& c = s.pairs;
    const std::size_t m = c.first.size();
    same(c.second.size(), m, "the pair store's second particles");
    same(c.history.size(), m, "the pair store's histories");
    for (const auto* v : {&c.force_on_first, &c.torque_on_first, &c.torque_on_second}) same(v->size(), m, "a pair array");
    for (const auto* v : {&c.normal_force, &c.overlap, &c.bound_stiffness, &c.elastic_energy})
        same(v->size(), m, "a pair array");
    same(c.regime.size(), m, "the pair regimes");
    same(c.particle_offset.size(), n + 1, "the per-particle offsets");
    same(c.particle_entry.size(), 2 * m, "the per-particle contact lists");
    for (std::size_t k = 0; k < m; ++k)
        if (!(c.first[k] < c.second[k] && c.second[k] < n)) r.fail(fmt::format("pair {} is not i < j < {}", k, n));
    for (std::size_t i = 0; i < n; ++i)
        if (c.particle_offset[i] > c.particle_offset[i + 1] || c.particle_offset[i + 1] > 2 * m)
            r.fail(fmt::format("the per-particle offsets are not increasing at particle {}", i));
    for (std::uint32_t e : c.particle_entry)
        if ((e >> 1) >= m) r.fail(fmt::format("a per-particle list names contact {} of {}", e >> 1, m));
}

// ---- run ----
void put_bed(ByteWriter& w, const dem::BedState& b) {
    for (double v : {b.time, b.punch_position, b.bed_height, b.relative_density, b.upper_punch_pressure,
                     b.lower_punch_pressure, b.die_wall_pressure, b.coordination_number,
                     b.mechanical_coordination_number, b.fraction_elastic, b.fraction_plastic, b.fraction_unloading,
                     b.fraction_capped})
        w.f64(v);
    w.i64(b.contacts);
    w.f64(b.kinetic_energy);
    w.f64(b.elastic_energy);
}
void get_bed(ByteReader& r, dem::BedState& b) {
    for (double* v : {&b.time, &b.punch_position, &b.bed_height, &b.relative_density, &b.upper_punch_pressure,
                      &b.lower_punch_pressure, &b.die_wall_pressure, &b.coordination_number,
                      &b.mechanical_coordination_number, &b.fraction_elastic, &b.fraction_plastic,
                      &b.fraction_unloading, &b.fraction_capped})
        *v = r.f64();
    b.contacts = r.i64();
    b.kinetic_energy = r.f64();
    b.elastic_energy = r.f64();
}

void put_row(ByteWriter& w, const dem::CurveRow& row) {
    put_bed(w, row.bed);
    w.string(row.phase);
    w.f64(row.inertial_number);
    w.f64(row.punch_work);
}
dem::CurveRow get_row(ByteReader& r) {
    dem::CurveRow row;
    get_bed(r, row.bed);
    row.phase = r.string();
    row.inertial_number = r.f64();
    row.punch_work = r.f64();
    return row;
}
constexpr std::size_t row_min_bytes = 16 * 8 + 8 + 2 * 8;

void put_fill(ByteWriter& w, const dem::FillResult& f) {
    w.f64(f.settle_time);
    w.i64(f.steps);
    w.f64(f.kinetic_ratio);
    w.f64(f.column_height);
}
void get_fill(ByteReader& r, dem::FillResult& f) {
    f.settle_time = r.f64();
    f.steps = r.i64();
    f.kinetic_ratio = r.f64();
    f.column_height = r.f64();
}

void put_sphere(ByteWriter& w, const dem::SphereSpec& s) {
    put_vec3(w, s.position);
    w.f64(s.radius);
}
dem::SphereSpec get_sphere(ByteReader& r) {
    dem::SphereSpec s;
    s.position = get_vec3(r);
    s.radius = r.f64();
    return s;
}

void put_result(ByteWriter& w, const dem::DieRunResult& o) {
    w.i64(o.particle_count);
    for (double v : {o.time_step, o.rayleigh_time, o.mean_diameter}) w.f64(v);
    put_fill(w, o.fill);
    w.boolean(o.from_packing);
    put(w, o.filled_bed);
    put_bed(w, o.initial);
    put_doubles(w, o.neighbours.distance_ratio);
    put_doubles(w, o.neighbours.all);
    put_doubles(w, o.neighbours.interior);
    w.i64(o.neighbours.interior_particles);
    for (double v : {o.fill_seconds, o.peak_pressure, o.peak_density, o.height_at_peak, o.final_height,
                     o.final_density, o.elastic_recovery})
        w.f64(v);
    w.boolean(o.unloaded);
    for (long v : {o.compaction_steps, o.rebuilds, o.contact_evaluations}) w.i64(v);
    for (double v : {o.compaction_seconds, o.min_stable_time_step, o.max_inertial_number, o.inertial_number_at_peak,
                     o.max_kinetic_to_elastic, o.kinetic_to_elastic_at_peak, o.punch_work, o.elastic_energy_at_peak,
                     o.final_elastic_energy, o.final_kinetic_energy, o.gravity_work, o.dissipated})
        w.f64(v);
    put_seq(w, o.warnings, put_string);
}
void get_result(ByteReader& r, dem::DieRunResult& o) {
    o.particle_count = r.i64();
    for (double* v : {&o.time_step, &o.rayleigh_time, &o.mean_diameter}) *v = r.f64();
    get_fill(r, o.fill);
    o.from_packing = r.boolean();
    get(r, o.filled_bed);
    get_bed(r, o.initial);
    get_doubles(r, o.neighbours.distance_ratio);
    get_doubles(r, o.neighbours.all);
    get_doubles(r, o.neighbours.interior);
    o.neighbours.interior_particles = r.i64();
    for (double* v : {&o.fill_seconds, &o.peak_pressure, &o.peak_density, &o.height_at_peak, &o.final_height,
                      &o.final_density, &o.elastic_recovery})
        *v = r.f64();
    o.unloaded = r.boolean();
    for (long* v : {&o.compaction_steps, &o.rebuilds, &o.contact_evaluations}) *v = r.i64();
    for (double* v : {&o.compaction_seconds, &o.min_stable_time_step, &o.max_inertial_number,
                      &o.inertial_number_at_peak, &o.max_kinetic_to_elastic, &o.kinetic_to_elastic_at_peak,
                      &o.punch_work, &o.elastic_energy_at_peak, &o.final_elastic_energy, &o.final_kinetic_energy,
                      &o.gravity_work, &o.dissipated})
        *v = r.f64();
    get_seq(r, o.warnings, 8, get_string);
}

}  // namespace

void put(ByteWriter& w, const dem::SimulationState& s) {
    put_settings(w, s.settings);
    put_walls(w, s.walls);
    put_particles(w, s.particles);
    put_pairs(w, s.pairs);
    for (const auto& c : s.wall) put_wall_contacts(w, c);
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
    get_walls(r, s.walls);
    get_particles(r, s.particles);
    get_pairs(r, s.pairs);
    for (auto& c : s.wall) get_wall_contacts(r, c);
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

void put(ByteWriter& w, const dem::DieRunProgress& p) {
    w.u8(static_cast<std::uint8_t>(p.phase));
    w.i64(p.phase_steps);
    put_result(w, p.result);
    put_fill(w, p.settling.result);
    w.f64(p.settling.start_time);
    w.f64(p.settling.fall_time);
    put_vec3s(w, p.reference.position);
    put_walls(w, p.reference.walls);
    for (long v : {p.sample_interval, p.dwell_steps, p.steps_at_start, p.rebuilds_at_start, p.evaluations_at_start})
        w.i64(v);
    for (double v : {p.work_at_start, p.energy_at_start, p.gravity_energy_at_start, p.initial_height, p.solid_height})
        w.f64(v);
    w.u64(p.next_snapshot);
    put(w, p.loading_rows);
}

void get(ByteReader& r, dem::DieRunProgress& p) {
    p.phase = get_enum<dem::RunPhase>(r, dem::run_phase_count, "run phase");
    p.phase_steps = r.i64();
    get_result(r, p.result);
    get_fill(r, p.settling.result);
    p.settling.start_time = r.f64();
    p.settling.fall_time = r.f64();
    get_vec3s(r, p.reference.position);
    get_walls(r, p.reference.walls);
    for (long* v : {&p.sample_interval, &p.dwell_steps, &p.steps_at_start, &p.rebuilds_at_start, &p.evaluations_at_start})
        *v = r.i64();
    for (double* v : {&p.work_at_start, &p.energy_at_start, &p.gravity_energy_at_start, &p.initial_height, &p.solid_height})
        *v = r.f64();
    p.next_snapshot = static_cast<std::size_t>(r.u64());
    get(r, p.loading_rows);
    // The loops take phase_steps % sample_interval.
    if (p.sample_interval < 1) r.fail(fmt::format("the sample interval {} is not positive", p.sample_interval));
}

void put(ByteWriter& w, const std::vector<dem::CurveRow>& rows) { put_seq(w, rows, put_row); }
void get(ByteReader& r, std::vector<dem::CurveRow>& rows) { get_seq(r, rows, row_min_bytes, get_row); }

void put(ByteWriter& w, const std::vector<dem::SphereSpec>& bed) { put_seq(w, bed, put_sphere); }
void get(ByteReader& r, std::vector<dem::SphereSpec>& bed) { get_seq(r, bed, 32, get_sphere); }

}  // namespace granpress::io
