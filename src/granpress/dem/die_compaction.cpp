#include "granpress/dem/die_compaction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "granpress/dem/bed_health.hpp"
#include "granpress/dem/memory_estimate.hpp"
#include "granpress/dem/time_step.hpp"

namespace granpress::dem {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Granules needed to fill `height` at about random loose packing (only when the card gives a
// fill height instead of a count): 0.6 of the column's volume.
long count_for_height(const Material& m, double die_radius, double height) {
    std::mt19937_64 rng(12345);
    double mean_volume = 0.0;
    const int draws = 20000;
    for (int k = 0; k < draws; ++k) mean_volume += std::pow(m.size.sample_diameter(rng), 3) * std::numbers::pi / 6.0;
    mean_volume /= draws;
    return std::max(1L, std::lround(0.6 * std::numbers::pi * die_radius * die_radius * height / mean_volume));
}

double top_of(const Particles& p) {
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z + p.radius[i]);
    return top;
}

}  // namespace

DieRunResult run_die_compaction(const DieRunInput& in, const DieObservers& obs) {
    DieRunResult out;
    const RunSettings& rs = in.settings;
    const Protocol& protocol = in.protocol;
    const double density = rs.density_scaling * in.material.true_density;
    const double die_radius = in.die.radius();
    if (!(protocol.punch_speed > 0.0)) throw InputError("[protocol] punch_speed: needed for a DEM run (e.g. \"0.02 m/s\")");
    const auto t_fill = Clock::now();

    Particles particles;
    if (in.packing) {
        require_memory(estimated_memory_bytes(static_cast<long>(in.packing->size())),
                       fmt::format("a DEM bed of {} granules", in.packing->size()), "use a smaller packing");
        for (const auto& s : *in.packing) particles.add(s.position, s.radius, density);
        out.from_packing = true;
    } else {
        std::mt19937_64 rng(rs.seed);
        const long count = in.fill.particle_count ? *in.fill.particle_count
                                                  : count_for_height(in.material, die_radius, in.fill.fill_height.value_or(0.0));
        require_memory(estimated_memory_bytes(count), fmt::format("a DEM bed of {} granules", count),
                       "reduce [die] particle_count (or fill_height)");
        particles = insert_spheres(in.material, die_radius, count, density, rs.fill.insertion_fraction, rng);
    }
    out.particle_count = static_cast<long>(particles.size());
    double r_min = particles.radius.empty() ? 0.0 : particles.radius[0], diameter_sum = 0.0;
    for (double r : particles.radius) {
        r_min = std::min(r_min, r);
        diameter_sum += 2.0 * r;
    }
    out.mean_diameter = diameter_sum / std::max<std::size_t>(1, particles.size());
    out.rayleigh_time = rayleigh_time(in.material, r_min, rs.density_scaling);
    EngineSettings es;
    es.time_step = (in.packing ? rs.time_step_factor : rs.fill.time_step_factor) * out.rayleigh_time;
    es.density_scaling = rs.density_scaling;
    es.gravity = {0.0, 0.0, -rs.gravity};
    es.damping_ratio = in.packing ? rs.damping_ratio : rs.fill.damping_ratio;
    es.skin = rs.skin_ratio * 2.0 * r_min;
    es.normal_model = rs.normal_model;
    es.rebuild_every = rs.rebuild_every;
    es.parallel_threshold = rs.parallel_threshold;
    out.time_step = es.time_step;
    DieWalls walls;
    walls.die_radius = die_radius;
    walls.lower_z = 0.0;
    walls.upper_z = top_of(particles) + 2.0 * r_min;
    Simulation sim(in.material, es, walls, std::move(particles));
    if (!in.packing && rs.gravity > 0.0) out.fill = settle(sim, rs.fill, rs.gravity, obs.on_fill_check);
    sim.settings().damping_ratio = rs.damping_ratio;
    sim.settings().time_step = rs.time_step_factor * out.rayleigh_time;
    out.time_step = sim.settings().time_step;

    // The filled bed: the upper punch brought down to touch its highest sphere.
    sim.walls().upper_z = top_of(sim.particles());
    sim.compute_forces();
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        out.filled_bed.push_back({sim.particles().position[i], sim.particles().radius[i]});
    out.initial = measure_bed(sim);
    std::vector<double> ratios;
    for (int k = 0; k <= 50; ++k) ratios.push_back(1.0 + 0.01 * k);
    out.neighbours = neighbour_count(sim.particles(), sim.walls(), ratios);
    const ReferenceBed reference{sim.particles().position, sim.walls()};
    out.fill_seconds = seconds_since(t_fill);
    if (obs.on_snapshot) obs.on_snapshot("fill", sim, reference);

    // Compaction.
    const auto t_run = Clock::now();
    const long steps_at_start = sim.step_count(), rebuilds_at_start = sim.rebuild_count();
    const long evaluations_at_start = sim.contact_evaluations();
    const double work_at_start = sim.punch_work();
    const double energy_at_start = out.initial.kinetic_energy + out.initial.elastic_energy;
    const double gravity_energy_at_start = sim.gravitational_energy();
    const double area = sim.walls().area();
    const double h0 = sim.walls().height();
    const double dt = out.time_step;
    const long sample_interval = std::max(1L, std::lround(h0 / rs.curve_samples / (protocol.punch_speed * dt)));
    std::vector<double> snapshots = rs.snapshot_densities;
    std::sort(snapshots.begin(), snapshots.end());
    std::size_t next_snapshot = 0;
    while (next_snapshot < snapshots.size() && snapshots[next_snapshot] <= out.initial.relative_density) ++next_snapshot;
    out.min_stable_time_step = sim.stable_time_step();
    std::vector<CurveRow> loading_rows;

    // A kinetic energy below a thousandth of lifting the bed by one granule is noise, not a blow-up.
    double energy_floor = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        energy_floor += 1e-3 * sim.particles().mass[i] *
                        (rs.gravity * 2.0 * sim.particles().radius[i] + protocol.punch_speed * protocol.punch_speed);
    auto row_of = [&](const std::string& phase) {
        check_bed_health(sim, energy_at_start + (sim.punch_work() - work_at_start) +
                                  (gravity_energy_at_start - sim.gravitational_energy()), energy_floor);
        CurveRow row;
        row.bed = measure_bed(sim);
        row.phase = phase;
        row.inertial_number = inertial_number(sim, row.bed, out.mean_diameter);
        row.punch_work = sim.punch_work() - work_at_start;
        return row;
    };
    auto emit = [&](const CurveRow& row) {
        if (obs.on_sample) obs.on_sample(row);
    };
    const double target_pressure = protocol.target_pressure.value_or(0.0);
    const double target_density = protocol.target_density.value_or(0.0);
    auto loading_progress = [&](const BedState& b) {
        return protocol.target_pressure ? std::clamp(b.upper_punch_pressure / target_pressure, 0.0, 1.0)
                                        : std::clamp((b.relative_density - out.initial.relative_density) /
                                                         (target_density - out.initial.relative_density), 0.0, 1.0);
    };
    auto step = [&] {
        sim.step();
        out.min_stable_time_step = std::min(out.min_stable_time_step, sim.stable_time_step());
    };

    // Loading: displacement-controlled at the punch speed.
    sim.walls().upper_velocity = -protocol.punch_speed;
    emit(row_of("loading"));
    const double solid_height = sim.particles().solid_volume() / area;
    for (long k = 1;; ++k) {
        step();
        const double pressure = sim.wall_force(Wall::upper_punch) / area;
        const double height = sim.walls().height();
        const double d = sim.particles().solid_volume() / (area * height);
        while (next_snapshot < snapshots.size() && d >= snapshots[next_snapshot]) {
            if (obs.on_snapshot) obs.on_snapshot(fmt::format("D={:.3f}", snapshots[next_snapshot]), sim, reference);
            ++next_snapshot;
        }
        const bool done = protocol.target_pressure ? pressure >= target_pressure : d >= target_density;
        if (k % sample_interval == 0 || done) {
            CurveRow row = row_of("loading");
            emit(row);
            loading_rows.push_back(row);
            if (obs.on_progress) obs.on_progress(0.8 * loading_progress(row.bed), row.bed);
        }
        if (done) break;
        if (height < 0.5 * solid_height)
            throw NumericalError(fmt::format("loading: the bed reached relative density {:.3g} (height {:.4g} m) without "
                                             "reaching the target; the punch would pass through the spheres", d, height));
    }
    out.peak_pressure = sim.wall_force(Wall::upper_punch) / area;
    out.height_at_peak = sim.walls().height();
    out.peak_density = sim.particles().solid_volume() / (area * out.height_at_peak);
    const BedState peak = measure_bed(sim);
    out.elastic_energy_at_peak = peak.elastic_energy;
    out.inertial_number_at_peak = inertial_number(sim, peak, out.mean_diameter);
    out.kinetic_to_elastic_at_peak = peak.elastic_energy > 0.0 ? peak.kinetic_energy / peak.elastic_energy : 0.0;
    for (const CurveRow& row : loading_rows) {
        if (row.bed.upper_punch_pressure < 0.01 * out.peak_pressure) continue;
        out.max_inertial_number = std::max(out.max_inertial_number, row.inertial_number);
        if (row.bed.elastic_energy > 0.0)
            out.max_kinetic_to_elastic = std::max(out.max_kinetic_to_elastic, row.bed.kinetic_energy / row.bed.elastic_energy);
    }
    if (out.peak_density >= 1.0)
        out.warnings.push_back(fmt::format("relative density reached {:.4f} >= 1: overlaps count solid volume twice "
                                           "(DESIGN 1.3); the contact law is outside its range", out.peak_density));
    if (obs.on_snapshot) obs.on_snapshot("peak", sim, reference);

    if (protocol.dwell > 0.0) {
        sim.walls().upper_velocity = 0.0;
        const long dwell_steps = std::lround(protocol.dwell / dt);
        for (long k = 1; k <= dwell_steps; ++k) {
            step();
            if (k % sample_interval == 0 || k == dwell_steps) emit(row_of("dwell"));
        }
    }
    if (protocol.unload) {
        // Unloading ends below 1e-4 of the peak (DESIGN 1.6): near-lateral contacts stay closed.
        sim.walls().upper_velocity = protocol.punch_speed;
        const double stop = unloading_end_fraction * out.peak_pressure;
        for (long k = 1;; ++k) {
            step();
            const double pressure = sim.wall_force(Wall::upper_punch) / area;
            const bool done = pressure < stop;
            if (k % sample_interval == 0 || done) {
                const CurveRow row = row_of("unloading");
                emit(row);
                const double fraction = pressure > 0.0 ? std::log(out.peak_pressure / pressure) / std::log(1.0 / unloading_end_fraction) : 1.0;
                if (obs.on_progress) obs.on_progress(0.8 + 0.2 * std::clamp(fraction, 0.0, 1.0), row.bed);
            }
            if (done) break;
            if (sim.walls().height() > 2.0 * h0)
                throw NumericalError("unloading: the punch rose to twice the fill height without the pressure falling "
                                     "below 1e-4 of its peak");
        }
        out.unloaded = true;
    }
    out.final_height = sim.walls().height();
    out.final_density = sim.particles().solid_volume() / (area * out.final_height);
    out.elastic_recovery = (out.final_height - out.height_at_peak) / out.height_at_peak;
    const BedState end = measure_bed(sim);
    out.final_elastic_energy = end.elastic_energy;
    out.final_kinetic_energy = end.kinetic_energy;
    out.punch_work = sim.punch_work() - work_at_start;
    out.gravity_work = gravity_energy_at_start - sim.gravitational_energy();
    out.dissipated = out.punch_work + out.gravity_work - (end.kinetic_energy + end.elastic_energy - energy_at_start);
    out.compaction_steps = sim.step_count() - steps_at_start;
    out.rebuilds = sim.rebuild_count() - rebuilds_at_start;
    out.contact_evaluations = sim.contact_evaluations() - evaluations_at_start;
    out.compaction_seconds = seconds_since(t_run);
    if (obs.on_snapshot) obs.on_snapshot("end", sim, reference);
    if (obs.on_progress) obs.on_progress(1.0, end);
    return out;
}

}  // namespace granpress::dem
