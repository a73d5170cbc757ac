// granpress dem: die compaction of a granule bed by the DEM engine (issue 4, DESIGN 1.7, 3.1),
// with checkpoints and resume for long runs (issue 7).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "granpress/cli/common.hpp"
#include "granpress/contact/contact_law.hpp"
#include "granpress/core/error.hpp"
#include "granpress/core/interrupt.hpp"
#include "granpress/dem/die_compaction.hpp"
#include "granpress/dem/die_run_state.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/checkpoint.hpp"
#include "granpress/io/dem_output.hpp"
#include "granpress/io/dem_run_inputs.hpp"
#include "granpress/io/packing.hpp"
#include "granpress/io/vtu.hpp"

namespace granpress::cli::commands {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// --resume DIR takes everything from the checkpoint; a flag that would change the run is refused
// rather than silently ignored.
void check_resume_flags(const DemOptions& o) {
    const std::pair<const char*, bool> given[] = {
        {"--material", !o.material.empty()},   {"--scenario", !o.scenario.empty()},
        {"--out-dir", !o.out_dir.empty()},     {"--packing", !o.packing.empty()},
        {"--seed", o.seed.has_value()},        {"--density-scaling", o.density_scaling.has_value()},
        {"--time-step-factor", o.time_step_factor.has_value()}, {"--model", !o.model.empty()}};
    for (const auto& [flag, set] : given)
        if (set)
            throw InputError(fmt::format("option {}: --resume DIR takes the run's inputs from its checkpoint (only "
                                         "--threads and --checkpoint-every may be given with it)", flag));
}

io::DemCheckpoint load_for_resume(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("option --resume: {}: no such run directory", dir));
    const fs::path path = fs::path(dir) / io::checkpoint_file_name;
    if (!fs::exists(path, ec)) {
        if (fs::exists(fs::path(dir) / "summary.json", ec))
            throw InputError(fmt::format("option --resume: the run in {} is complete (summary.json is there and no {}): "
                                         "nothing to resume", dir, io::checkpoint_file_name));
        throw InputError(fmt::format("option --resume: {}: no checkpoint; one is written every --checkpoint-every "
                                     "seconds, so a run started without it or killed before its first checkpoint must "
                                     "be started again", path.string()));
    }
    return io::read_checkpoint(path.string());
}

}  // namespace

void run_dem(const DemOptions& o) {
    install_interrupt_handlers();
    const auto t0 = Clock::now();
    io::DemRunInputs inputs;
    std::optional<io::DemCheckpoint> resumed;
    std::string dir;
    if (!o.resume.empty()) {
        check_resume_flags(o);
        dir = o.resume;
        resumed = load_for_resume(dir);
        inputs = resumed->inputs;
        if (resumed->granpress_version != GRANPRESS_VERSION)
            fmt::print(stderr, "granpress dem: warning: the checkpoint was written by granpress {}, this is {}: the "
                               "result may differ in the last bits from an uninterrupted run\n",
                       resumed->granpress_version, GRANPRESS_VERSION);
        if (o.threads > 0) inputs.threads = o.threads;
    } else {
        for (const auto& [flag, value] : {std::pair{"--material", &o.material}, std::pair{"--scenario", &o.scenario},
                                          std::pair{"--out-dir", &o.out_dir}})
            if (value->empty()) throw InputError(fmt::format("option {} is required (or --resume DIR)", flag));
        inputs = io::read_dem_run_inputs(o.material, o.scenario, o.packing);
        inputs.seed = o.seed;
        inputs.density_scaling = o.density_scaling;
        inputs.time_step_factor = o.time_step_factor;
        inputs.model = o.model;
        inputs.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
        dir = o.out_dir;
    }
    if (!o.checkpoint_every.empty()) {
        inputs.checkpoint_every = quantity_flag("--checkpoint-every", o.checkpoint_every, dim::time);
        if (!(inputs.checkpoint_every > 0.0))
            throw InputError(fmt::format("option --checkpoint-every: {} is not a positive time (e.g. \"30 s\")",
                                         o.checkpoint_every));
    }
    const io::DemRun prepared = io::prepare_dem_run(inputs);
    const dem::DieRunInput& in = prepared.input;
    const int threads = inputs.threads;
    omp_set_num_threads(threads);

    fs::create_directories(dir);
    const std::string checkpoint_path = (fs::path(dir) / io::checkpoint_file_name).string();
    if (!resumed) {
        // Marks of an earlier run in this directory: its checkpoint would otherwise be resumed,
        // and its summary taken for this run's.
        std::error_code ec;
        for (const std::string& stale : {checkpoint_path, checkpoint_path + ".tmp", dir + "/summary.json"})
            fs::remove(stale, ec);
    }
    std::vector<dem::CurveRow> rows = resumed ? resumed->curve : std::vector<dem::CurveRow>{};
    std::vector<io::SnapshotEntry> snapshot_log = resumed ? resumed->snapshots : std::vector<io::SnapshotEntry>{};
    const double seconds_before = resumed ? resumed->wall_seconds : 0.0;
    const long resumes = resumed ? resumed->resumes + 1 : 0;
    const bool checkpointing = inputs.checkpoint_every > 0.0;
    const bool terminal = isatty(fileno(stderr));

    dem::DieObservers obs;
    obs.on_sample = [&](const dem::CurveRow& row) { rows.push_back(row); };
    obs.on_snapshot = [&](const std::string& label, const dem::Simulation& sim, const dem::ReferenceBed& ref) {
        const auto index = static_cast<long>(snapshot_log.size());
        const dem::ParticleSnapshot s = dem::take_particle_snapshot(sim);
        io::write_particles_vtu(dir + "/" + io::snapshot_vtu_name(index), s);
        io::write_contacts_csv(dir + "/" + io::snapshot_contacts_name(index), dem::contact_records(sim, ref));
        snapshot_log.push_back({index, label, s.time, s.relative_density, s.upper_punch_pressure});
    };
    // With checkpoints a signal is answered between two steps, by a checkpoint (below).
    const char* stopped = "stopped by a signal; partial curve kept as curve.csv.partial";
    obs.on_progress = [&, t_start = Clock::now(), f_start = -1.0](double fraction, const dem::BedState& b) mutable {
        if (interrupt_requested() && !checkpointing) throw Interrupted(stopped);
        if (!terminal) return;
        if (f_start < 0.0) f_start = fraction;  // a resumed run: the rate of this piece
        const double elapsed = seconds_since(t_start);
        const double eta = fraction > f_start ? elapsed * (1.0 - fraction) / (fraction - f_start) : 0.0;
        fmt::print(stderr, "\r  {:5.1f} %  D = {:.4f}  P = {:9.4g} MPa  ETA {:5.0f} s   ", 100.0 * fraction,
                   b.relative_density, b.upper_punch_pressure * 1e-6, eta);
        if (fraction >= 1.0) fmt::print(stderr, "\n");
    };
    obs.on_fill_check = [&](double ratio) {
        if (interrupt_requested() && !checkpointing) throw Interrupted("stopped by a signal while filling");
        if (terminal) fmt::print(stderr, "\r  filling: kinetic-energy ratio {:.3e} (settled below {:.1e})   ", ratio,
                                 in.settings.fill.kinetic_ratio);
    };
    auto last_checkpoint = Clock::now();
    if (checkpointing) {
        obs.checkpoint_due = [&] { return interrupt_requested() || seconds_since(last_checkpoint) >= inputs.checkpoint_every; };
        obs.on_checkpoint = [&](const dem::DieRunCheckpoint& state) {
            io::write_checkpoint(checkpoint_path, {GRANPRESS_VERSION, inputs, state, rows, snapshot_log,
                                                   seconds_before + seconds_since(t0), resumes});
            last_checkpoint = Clock::now();
            if (interrupt_requested())
                throw Interrupted(fmt::format("stopped by a signal; checkpoint written, partial curve kept as "
                                              "curve.csv.partial: go on with granpress dem --resume {}", dir));
        };
    }
    auto curve_table = [&] {
        io::CsvTable curve = io::make_curve_table();
        for (const auto& row : rows) io::add_curve_row(curve, row);
        return curve;
    };

    dem::DieRunResult result;
    try {
        result = resumed ? dem::resume_die_compaction(in, obs, resumed->run) : dem::run_die_compaction(in, obs);
    } catch (const std::exception&) {  // interrupted or unstable: keep what was sampled, as .partial
        io::AtomicFile partial(dir + "/curve.csv");
        partial.stream() << curve_table().to_string();
        partial.commit_partial();
        throw;
    }
    resumed.reset();
    io::write_csv(dir + "/curve.csv", curve_table());
    std::vector<io::PvdEntry> pvd;
    nlohmann::json snapshots = nlohmann::json::array();
    for (const auto& s : snapshot_log) {
        pvd.push_back({s.time, io::snapshot_vtu_name(s.index)});
        snapshots.push_back({{"index", s.index}, {"label", s.label}, {"time_s", s.time},
                             {"relative_density", s.relative_density}, {"upper_punch_pressure_Pa", s.upper_punch_pressure}});
    }
    io::write_pvd(dir + "/particles.pvd", pvd);
    io::write_packing_csv(dir + "/filled_bed.csv", result.filled_bed);
    io::write_lammps_data(dir + "/filled_bed.lammps", result.filled_bed, in.die.radius(), result.initial.bed_height,
                          in.material.true_density, fmt::format("granpress dem filled bed, {}", prepared.scenario_name));
    nlohmann::json echo = {{"material", inputs.material_path}, {"scenario", inputs.scenario_path},
                           {"scenario_name", prepared.scenario_name},
                           {"packing", inputs.packing_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(inputs.packing_path)},
                           {"die_diameter_m", in.die.diameter},
                           {"particle_count", in.fill.particle_count ? nlohmann::json(*in.fill.particle_count) : nlohmann::json(nullptr)},
                           {"target_pressure_Pa", in.protocol.target_pressure ? nlohmann::json(*in.protocol.target_pressure) : nlohmann::json(nullptr)},
                           {"target_density", in.protocol.target_density ? nlohmann::json(*in.protocol.target_density) : nlohmann::json(nullptr)},
                           {"punch_speed_m_per_s", in.protocol.punch_speed},
                           {"unload", in.protocol.unload},
                           {"dwell_s", in.protocol.dwell},
                           {"unloading_end_fraction", unloading_end_fraction},
                           {"checkpoint_every_s", checkpointing ? nlohmann::json(inputs.checkpoint_every) : nlohmann::json(nullptr)}};
    const double piece = seconds_since(t0);
    const double wall = seconds_before + piece;
    nlohmann::json summary = io::dem_summary(in, result, echo, threads, wall);
    summary["timing"]["wall_seconds"] = wall;
    summary["timing"]["resumes"] = resumes;
    summary["timing"]["last_piece_seconds"] = piece;
    summary["timing"]["note"] = "wall_seconds (= total_seconds) sums the pieces of a resumed run, each up to the "
                                "checkpoint the next piece started from; fill and compaction seconds likewise";
    summary["snapshots"] = snapshots;
    summary["files"] = {"curve.csv", "particles.pvd", "particles_NNNN.vtu", "contacts_NNNN.csv", "filled_bed.csv",
                        "filled_bed.lammps", "summary.json"};
    io::write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
    // The run is complete: its checkpoint is of no more use (and --resume now says so).
    std::error_code ec;
    fs::remove(checkpoint_path, ec);
    for (const auto& w : result.warnings) fmt::print(stderr, "granpress dem: warning: {}\n", w);
    fmt::print("granpress dem: {} granules, D0 = {:.4f}, Z0 = {:.3f}; peak {:.4g} MPa at D = {:.4f}; ", result.particle_count,
               result.initial.relative_density, result.initial.coordination_number, result.peak_pressure * 1e-6,
               result.peak_density);
    if (result.unloaded) fmt::print("unloaded to D = {:.4f} (elastic recovery {:.4f}); ", result.final_density, result.elastic_recovery);
    fmt::print("{} steps in {:.1f} s{}; wrote {}/summary.json\n", result.compaction_steps + result.fill.steps, wall,
               resumes ? fmt::format(" ({} pieces)", resumes + 1) : std::string(), dir);
}

void add_dem(CLI::App& app) {
    auto o = std::make_shared<DemOptions>();
    CLI::App* sub = app.add_subcommand("dem", "die compaction by the DEM engine: curve.csv, particles_NNNN.vtu + .pvd, "
                                              "contacts_NNNN.csv, filled_bed.csv/.lammps, summary.json");
    sub->add_option("--material", o->material, "material card (TOML); required unless --resume");
    sub->add_option("--scenario", o->scenario, "scenario card (TOML) with [die], [protocol], [dem]; required unless --resume");
    sub->add_option("--out-dir", o->out_dir, "output directory; required unless --resume");
    sub->add_option("--threads", o->threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores; a resumed run: "
                                             "the original's); the same count gives bitwise the same result")
        ->check(CLI::Range(1, 1024));
    sub->add_option("--packing", o->packing, "start from this packing (CSV x_m, y_m, z_m, radius_m) instead of filling");
    sub->add_option("--seed", o->seed, "overrides [dem] seed");
    sub->add_option("--density-scaling", o->density_scaling, "overrides [dem] density_scaling")->check(CLI::Range(1.0, 1e12));
    sub->add_option("--time-step-factor", o->time_step_factor, "overrides [dem] time_step_factor")->check(CLI::Range(1e-6, 1.0));
    sub->add_option("--model", o->model, "overrides [dem] normal_model")->check(CLI::IsMember(normal_model_choices()));
    sub->add_option("--checkpoint-every", o->checkpoint_every,
                    "write checkpoint.bin in the output directory every T of wall-clock time (\"30 s\", \"10 min\"; a bare number is "
                    "seconds), and on Ctrl-C/SIGTERM; removed when the run completes");
    sub->add_option("--resume", o->resume, "go on with the run in DIR from its checkpoint (inputs, flags and the "
                                           "curve so far come from it): the same curve.csv as the uninterrupted run");
    sub->callback([o] { run_dem(*o); });
}

}  // namespace granpress::cli::commands
