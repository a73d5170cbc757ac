#include "granpress/io/dem_run_codec.hpp"

#include <fmt/format.h>

#include "granpress/io/dem_state_codec.hpp"

namespace granpress::io {
namespace {

// Reminders, as in dem_state_codec.cpp: a changed size means a field was added or removed.
static_assert(sizeof(dem::BedState) == 128);
static_assert(sizeof(dem::FillResult) == 32);
static_assert(sizeof(dem::Settling) == 48);
static_assert(sizeof(dem::CurveRow) == 176);
static_assert(sizeof(dem::SphereSpec) == 32);
static_assert(sizeof(dem::ReferenceBed) == 64);
static_assert(sizeof(dem::NeighbourCount) == 80);
static_assert(sizeof(dem::DieRunResult) == 512);
static_assert(sizeof(dem::DieRunProgress) == 512 + 16 + 48 + 64 + 11 * 8 + 24);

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

void put(ByteWriter& w, const dem::DieRunProgress& p) {
    w.u8(static_cast<std::uint8_t>(p.phase));
    w.i64(p.phase_steps);
    put_result(w, p.result);
    put_fill(w, p.settling.result);
    w.f64(p.settling.start_time);
    w.f64(p.settling.fall_time);
    put_vec3s(w, p.reference.position);
    put(w, p.reference.walls);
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
    get(r, p.reference.walls);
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
