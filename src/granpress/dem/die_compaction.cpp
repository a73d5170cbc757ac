#include "granpress/dem/die_compaction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "granpress/dem/bed_health.hpp"
#include "granpress/dem/die_run_state.hpp"
#include "granpress/dem/memory_estimate.hpp"
#include "granpress/dem/renumbering.hpp"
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

// The run as a sequence of steps: everything carried from one step to the next is in the
// Simulation and in DieRunProgress, so that a checkpoint can be taken between any two steps and
// a run built from it continues identically. Each phase change happens inside one advance(),
// never across a checkpoint.
class DieRun {
public:
    DieRun(const DieRunInput& in, const DieObservers& obs) : in_(in), obs_(obs) { start(); }
    DieRun(const DieRunInput& in, const DieObservers& obs, const DieRunCheckpoint& checkpoint)
        : in_(in), obs_(obs), p_(checkpoint.progress) {
        sim_.emplace(in_.material, checkpoint.simulation);
        sorted_snapshots();
    }

    DieRunResult run() {
        while (!finished_) {
            advance();
            if (!finished_ && obs_.checkpoint_due && obs_.on_checkpoint && obs_.checkpoint_due()) {
                bank_time();
                obs_.on_checkpoint(DieRunCheckpoint{sim_->state(), p_});
            }
        }
        return p_.result;
    }

private:
    Simulation& sim() { return *sim_; }
    double area() const { return sim_->walls().area(); }

    // Adds the wall-clock time since the last call to the phase's total: the pieces of a resumed
    // run add up (the time a killed piece spent after its last checkpoint is not known).
    void bank_time() {
        const double dt = seconds_since(banked_at_);
        (p_.phase == RunPhase::filling ? p_.result.fill_seconds : p_.result.compaction_seconds) += dt;
        banked_at_ = Clock::now();
    }

    void sorted_snapshots() {
        snapshots_ = in_.settings.snapshot_densities;
        std::sort(snapshots_.begin(), snapshots_.end());
    }

    void start() {
        DieRunResult& out = p_.result;
        const RunSettings& rs = in_.settings;
        const double density = rs.density_scaling * in_.material.true_density;
        const double die_radius = in_.die.radius();
        if (!(in_.protocol.punch_speed > 0.0))
            throw InputError("[protocol] punch_speed: needed for a DEM run (e.g. \"0.02 m/s\")");
        sorted_snapshots();
        Particles particles;
        if (in_.packing) {
            require_memory(estimated_memory_bytes(static_cast<long>(in_.packing->size())),
                           fmt::format("a DEM bed of {} granules", in_.packing->size()), "use a smaller packing");
            for (const auto& s : *in_.packing) particles.add(s.position, s.radius, density);
            out.from_packing = true;
        } else {
            std::mt19937_64 rng(rs.seed);
            const long count = in_.fill.particle_count
                                   ? *in_.fill.particle_count
                                   : count_for_height(in_.material, die_radius, in_.fill.fill_height.value_or(0.0));
            require_memory(estimated_memory_bytes(count), fmt::format("a DEM bed of {} granules", count),
                           "reduce [die] particle_count (or fill_height)");
            particles = insert_spheres(in_.material, die_radius, count, density, rs.fill.insertion_fraction, rng);
        }
        out.particle_count = static_cast<long>(particles.size());
        double r_min = particles.radius.empty() ? 0.0 : particles.radius[0], diameter_sum = 0.0;
        for (double r : particles.radius) {
            r_min = std::min(r_min, r);
            diameter_sum += 2.0 * r;
        }
        out.mean_diameter = diameter_sum / std::max<std::size_t>(1, particles.size());
        out.rayleigh_time = rayleigh_time(in_.material, r_min, rs.density_scaling);
        EngineSettings es;
        es.time_step = (in_.packing ? rs.time_step_factor : rs.fill.time_step_factor) * out.rayleigh_time;
        es.density_scaling = rs.density_scaling;
        es.gravity = {0.0, 0.0, -rs.gravity};
        es.damping_ratio = in_.packing ? rs.damping_ratio : rs.fill.damping_ratio;
        es.skin = rs.skin_ratio * 2.0 * r_min;
        es.normal_model = rs.normal_model;
        es.rebuild_every = rs.rebuild_every;
        es.parallel_threshold = rs.parallel_threshold;
        out.time_step = es.time_step;
        DieWalls walls;
        walls.die_radius = die_radius;
        walls.lower_z = 0.0;
        walls.upper_z = top_of(particles) + 2.0 * r_min;
        sim_.emplace(in_.material, es, walls, std::move(particles));
        if (!in_.packing && rs.gravity > 0.0) {
            p_.phase = RunPhase::filling;
            p_.settling = begin_settling(sim(), rs.gravity);
        } else {
            start_compaction();
        }
    }

    void advance() {
        switch (p_.phase) {
        case RunPhase::filling:
            if (settle_step(sim(), p_.settling, in_.settings.fill, in_.settings.gravity, obs_.on_fill_check)) {
                p_.result.fill = p_.settling.result;
                start_compaction();
            }
            return;
        case RunPhase::loading: return load();
        case RunPhase::dwell: return dwell();
        case RunPhase::unloading: return unload();
        }
    }

    void step() {
        sim().step();
        p_.result.min_stable_time_step = std::min(p_.result.min_stable_time_step, sim().stable_time_step());
        ++p_.phase_steps;
    }

    CurveRow row_of(const std::string& phase) {
        // Checked before every row, so that no row of a diverged bed is ever written.
        check_bed_health(sim(), p_.energy_at_start + (sim().punch_work() - p_.work_at_start) +
                                    (p_.gravity_energy_at_start - sim().gravitational_energy()),
                         kinetic_noise_floor(sim(), in_.settings.gravity, in_.protocol.punch_speed));
        CurveRow row;
        row.bed = measure_bed(sim());
        row.phase = phase;
        row.inertial_number = inertial_number(sim(), row.bed, p_.result.mean_diameter);
        row.punch_work = sim().punch_work() - p_.work_at_start;
        return row;
    }
    void emit(const CurveRow& row) {
        if (obs_.on_sample) obs_.on_sample(row);
    }
    void snapshot(const std::string& label) {
        if (obs_.on_snapshot) obs_.on_snapshot(label, sim(), p_.reference);
    }

    // The filled bed: the upper punch brought down to touch its highest sphere; loading begins.
    void start_compaction() {
        DieRunResult& out = p_.result;
        const RunSettings& rs = in_.settings;
        if (!in_.packing) {  // a bed of the engine's own making: numbered in its own slabs (dem/renumbering.hpp)
            SimulationState renamed = renumbered_by_slabs(sim().state());
            sim_.emplace(in_.material, std::move(renamed));
        }
        sim().settings().damping_ratio = rs.damping_ratio;
        sim().settings().time_step = rs.time_step_factor * out.rayleigh_time;
        out.time_step = sim().settings().time_step;
        sim().walls().upper_z = top_of(sim().particles());
        sim().compute_forces();
        for (std::size_t i = 0; i < sim().particles().size(); ++i)
            out.filled_bed.push_back({sim().particles().position[i], sim().particles().radius[i]});
        out.initial = measure_bed(sim());
        std::vector<double> ratios;
        for (int k = 0; k <= 50; ++k) ratios.push_back(1.0 + 0.01 * k);
        out.neighbours = neighbour_count(sim().particles(), sim().walls(), ratios);
        p_.reference = ReferenceBed{sim().particles().position, sim().walls()};
        p_.phase = RunPhase::filling;  // the time so far was the fill's
        bank_time();
        snapshot("fill");
        banked_at_ = Clock::now();  // the snapshot's writing is neither fill nor compaction

        p_.steps_at_start = sim().step_count();
        p_.rebuilds_at_start = sim().rebuild_count();
        p_.evaluations_at_start = sim().contact_evaluations();
        p_.work_at_start = sim().punch_work();
        p_.energy_at_start = out.initial.kinetic_energy + out.initial.elastic_energy;
        p_.gravity_energy_at_start = sim().gravitational_energy();
        p_.initial_height = sim().walls().height();
        p_.sample_interval = std::max(
            1L, std::lround(p_.initial_height / rs.curve_samples / (in_.protocol.punch_speed * out.time_step)));
        p_.next_snapshot = 0;
        while (p_.next_snapshot < snapshots_.size() && snapshots_[p_.next_snapshot] <= out.initial.relative_density)
            ++p_.next_snapshot;
        out.min_stable_time_step = sim().stable_time_step();

        // Loading: displacement-controlled at the punch speed.
        sim().walls().upper_velocity = -in_.protocol.punch_speed;
        p_.phase = RunPhase::loading;
        p_.phase_steps = 0;
        emit(row_of("loading"));
        p_.solid_height = sim().particles().solid_volume() / area();
    }

    // The share of the loading time: the punch moves at constant speed, so time goes with the punch
    // travel, 1 − D0/D. To a pressure target the final density is unknown; travel to D = 1 stands in
    // for it (the pressure share takes over when the target is low): the pressure alone grows
    // exponentially in the travel, and its ETA read hours in a run of twenty minutes.
    double loading_progress(const BedState& b) const {
        const Protocol& protocol = in_.protocol;
        const double d0 = p_.result.initial.relative_density;
        const auto travel_to = [&](double d) { return (1.0 - d0 / b.relative_density) / (1.0 - d0 / d); };
        const double share = protocol.target_pressure
                                 ? std::max(b.upper_punch_pressure / *protocol.target_pressure, std::min(travel_to(1.0), 0.99))
                                 : travel_to(protocol.target_density.value_or(1.0));
        return std::clamp(share, 0.0, 1.0);
    }

    void load() {
        step();
        const Protocol& protocol = in_.protocol;
        const double pressure = sim().wall_force(Wall::upper_punch) / area();
        const double height = sim().walls().height();
        const double d = sim().particles().solid_volume() / (area() * height);
        while (p_.next_snapshot < snapshots_.size() && d >= snapshots_[p_.next_snapshot]) {
            snapshot(fmt::format("D={:.3f}", snapshots_[p_.next_snapshot]));
            ++p_.next_snapshot;
        }
        const bool done = protocol.target_pressure ? pressure >= *protocol.target_pressure
                                                   : d >= protocol.target_density.value_or(0.0);
        if (p_.phase_steps % p_.sample_interval == 0 || done) {
            CurveRow row = row_of("loading");
            emit(row);
            p_.loading_rows.push_back(row);
            if (obs_.on_progress) obs_.on_progress(0.8 * loading_progress(row.bed), row.bed);
        }
        if (done) return finish_loading();
        if (height < 0.5 * p_.solid_height)
            throw NumericalError(fmt::format("loading: the bed reached relative density {:.3g} (height {:.4g} m) without "
                                             "reaching the target; the punch would pass through the spheres", d, height));
    }

    void finish_loading() {
        DieRunResult& out = p_.result;
        out.peak_pressure = sim().wall_force(Wall::upper_punch) / area();
        out.height_at_peak = sim().walls().height();
        out.peak_density = sim().particles().solid_volume() / (area() * out.height_at_peak);
        const BedState peak = measure_bed(sim());
        out.elastic_energy_at_peak = peak.elastic_energy;
        out.inertial_number_at_peak = inertial_number(sim(), peak, out.mean_diameter);
        out.kinetic_to_elastic_at_peak = peak.elastic_energy > 0.0 ? peak.kinetic_energy / peak.elastic_energy : 0.0;
        for (const CurveRow& row : p_.loading_rows) {
            if (row.bed.upper_punch_pressure < 0.01 * out.peak_pressure) continue;
            out.max_inertial_number = std::max(out.max_inertial_number, row.inertial_number);
            if (row.bed.elastic_energy > 0.0)
                out.max_kinetic_to_elastic =
                    std::max(out.max_kinetic_to_elastic, row.bed.kinetic_energy / row.bed.elastic_energy);
        }
        p_.loading_rows.clear();  // not needed any more: keeps later checkpoints small
        if (out.peak_density >= 1.0)
            out.warnings.push_back(fmt::format("relative density reached {:.4f} >= 1: overlaps count solid volume twice "
                                               "(DESIGN 1.3); the contact law is outside its range", out.peak_density));
        snapshot("peak");
        if (in_.protocol.dwell > 0.0) {
            sim().walls().upper_velocity = 0.0;
            p_.dwell_steps = std::lround(in_.protocol.dwell / out.time_step);
            if (p_.dwell_steps >= 1) {
                p_.phase = RunPhase::dwell;
                p_.phase_steps = 0;
                return;
            }
        }
        start_unloading();
    }

    void dwell() {
        step();
        if (p_.phase_steps % p_.sample_interval == 0 || p_.phase_steps == p_.dwell_steps) emit(row_of("dwell"));
        if (p_.phase_steps == p_.dwell_steps) start_unloading();
    }

    void start_unloading() {
        if (!in_.protocol.unload) return finish();
        // Unloading ends below 1e-4 of the peak (DESIGN 1.6): near-lateral contacts stay closed.
        sim().walls().upper_velocity = in_.protocol.punch_speed;
        p_.phase = RunPhase::unloading;
        p_.phase_steps = 0;
    }

    void unload() {
        step();
        const double peak = p_.result.peak_pressure;
        const double stop = unloading_end_fraction * peak;
        const double pressure = sim().wall_force(Wall::upper_punch) / area();
        const bool done = pressure < stop;
        if (p_.phase_steps % p_.sample_interval == 0 || done) {
            const CurveRow row = row_of("unloading");
            emit(row);
            const double fraction = pressure > 0.0 ? std::log(peak / pressure) / std::log(1.0 / unloading_end_fraction) : 1.0;
            if (obs_.on_progress) obs_.on_progress(0.8 + 0.2 * std::clamp(fraction, 0.0, 1.0), row.bed);
        }
        if (done) {
            p_.result.unloaded = true;
            return finish();
        }
        if (sim().walls().height() > 2.0 * p_.initial_height)
            throw NumericalError("unloading: the punch rose to twice the fill height without the pressure falling "
                                 "below 1e-4 of its peak");
    }

    void finish() {
        DieRunResult& out = p_.result;
        out.final_height = sim().walls().height();
        out.final_density = sim().particles().solid_volume() / (area() * out.final_height);
        out.elastic_recovery = (out.final_height - out.height_at_peak) / out.height_at_peak;
        const BedState end = measure_bed(sim());
        out.final_elastic_energy = end.elastic_energy;
        out.final_kinetic_energy = end.kinetic_energy;
        out.punch_work = sim().punch_work() - p_.work_at_start;
        out.gravity_work = p_.gravity_energy_at_start - sim().gravitational_energy();
        out.dissipated = out.punch_work + out.gravity_work - (end.kinetic_energy + end.elastic_energy - p_.energy_at_start);
        out.compaction_steps = sim().step_count() - p_.steps_at_start;
        out.rebuilds = sim().rebuild_count() - p_.rebuilds_at_start;
        out.contact_evaluations = sim().contact_evaluations() - p_.evaluations_at_start;
        bank_time();
        finished_ = true;
        snapshot("end");
        if (obs_.on_progress) obs_.on_progress(1.0, end);
    }

    const DieRunInput& in_;
    const DieObservers& obs_;
    DieRunProgress p_;
    std::optional<Simulation> sim_;
    std::vector<double> snapshots_;  // the snapshot densities, sorted
    Clock::time_point banked_at_ = Clock::now();
    bool finished_ = false;
};

}  // namespace

DieRunResult run_die_compaction(const DieRunInput& in, const DieObservers& obs) { return DieRun(in, obs).run(); }

DieRunResult resume_die_compaction(const DieRunInput& in, const DieObservers& obs, const DieRunCheckpoint& checkpoint) {
    return DieRun(in, obs, checkpoint).run();
}

}  // namespace granpress::dem
