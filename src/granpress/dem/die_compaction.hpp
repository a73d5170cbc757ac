#pragma once
// A whole die-compaction run (DESIGN 1.7): fill (or take a given packing), load with the upper
// punch at constant speed to the target pressure or density, dwell, unload until the upper-punch
// pressure falls below 1e-4 of its peak (DESIGN 1.6). Observers receive curve rows, snapshots and
// checkpoints (the whole state between two steps, from which the run can be taken up again with
// the same arithmetic: die_run_state.hpp); the run itself does no I/O.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "granpress/dem/bed_state.hpp"
#include "granpress/dem/filling.hpp"
#include "granpress/dem/run_settings.hpp"
#include "granpress/dem/snapshot.hpp"
#include "granpress/material/process.hpp"

namespace granpress::dem {

struct SphereSpec {
    Vec3 position;
    double radius = 0.0;
};

struct DieRunCheckpoint;  // die_run_state.hpp

struct CurveRow {
    BedState bed;
    std::string phase;  // "loading", "dwell", "unloading"
    double inertial_number = 0.0;
    double punch_work = 0.0;  // J, by the upper punch since the start of compaction
};

struct DieObservers {
    std::function<void(const CurveRow&)> on_sample;
    // `label` is "fill", "D=0.700", "peak" or "end".
    std::function<void(const std::string& label, const Simulation&, const ReferenceBed&)> on_snapshot;
    // Fraction of the run done (0..1) and the current state; may throw Interrupted.
    std::function<void(double fraction, const BedState&)> on_progress;
    // Called while filling with the kinetic-energy ratio; may throw Interrupted.
    std::function<void(double kinetic_ratio)> on_fill_check;
    // Asked between every two steps, filling included (cheap: a clock read); when it says yes,
    // on_checkpoint gets the whole state there. on_checkpoint may throw Interrupted once it has
    // saved the state (a signal: the run can be resumed from it).
    std::function<bool()> checkpoint_due;
    std::function<void(const DieRunCheckpoint&)> on_checkpoint;
};

struct DieRunInput {
    Material material;
    Die die;
    Fill fill;
    Protocol protocol;
    RunSettings settings;
    std::optional<std::vector<SphereSpec>> packing;  // start from these instead of filling
};

struct DieRunResult {
    long particle_count = 0;
    double time_step = 0.0, rayleigh_time = 0.0;
    double mean_diameter = 0.0;
    // The filled bed.
    FillResult fill;
    bool from_packing = false;
    std::vector<SphereSpec> filled_bed;
    BedState initial;
    NeighbourCount neighbours;
    double fill_seconds = 0.0;
    // Compaction.
    double peak_pressure = 0.0, peak_density = 0.0, height_at_peak = 0.0, final_height = 0.0, final_density = 0.0;
    double elastic_recovery = 0.0;  // (H_end − H_peak) / H_peak
    bool unloaded = false;
    long compaction_steps = 0, rebuilds = 0;
    long contact_evaluations = 0;
    double compaction_seconds = 0.0;
    double min_stable_time_step = 0.0;  // smallest per-particle bound seen (DESIGN 1.7)
    // Quasi-static diagnostics on loading, over rows with P ≥ 1 % of the peak.
    double max_inertial_number = 0.0, inertial_number_at_peak = 0.0;
    double max_kinetic_to_elastic = 0.0, kinetic_to_elastic_at_peak = 0.0;
    // Energy balance of the compaction, J.
    double punch_work = 0.0, elastic_energy_at_peak = 0.0, final_elastic_energy = 0.0, final_kinetic_energy = 0.0;
    double gravity_work = 0.0;
    double dissipated = 0.0;  // punch work + gravity work − Δ(kinetic + elastic)
    std::vector<std::string> warnings;
};

DieRunResult run_die_compaction(const DieRunInput& input, const DieObservers& observers);
// Continues a run from a checkpoint that on_checkpoint received; `input` must be the one that run
// was started with. The rows, snapshots and checkpoints that follow are bitwise those the
// uninterrupted run gives after that point; timings add up over the pieces.
DieRunResult resume_die_compaction(const DieRunInput& input, const DieObservers& observers,
                                   const DieRunCheckpoint& checkpoint);

}  // namespace granpress::dem
