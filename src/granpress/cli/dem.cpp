// granpress dem: die compaction of a granule bed by the DEM engine (issue 4, DESIGN 1.7, 3.1).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "granpress/cli/common.hpp"
#include "granpress/contact/contact_law.hpp"
#include "granpress/core/error.hpp"
#include "granpress/dem/die_compaction.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/dem_card.hpp"
#include "granpress/io/dem_output.hpp"
#include "granpress/core/interrupt.hpp"
#include "granpress/io/packing.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/io/vtu.hpp"

namespace granpress::cli::commands {

void run_dem(const DemOptions& o) {
    install_interrupt_handlers();
    const auto t0 = std::chrono::steady_clock::now();
    const io::MaterialCard card = io::load_material_card(o.material);
    const io::ScenarioCard scenario = io::load_scenario_card(o.scenario);
    dem::DieRunInput in;
    in.material = card.material;
    in.die = scenario.die;
    in.fill = scenario.fill;
    in.protocol = scenario.protocol;
    in.settings = io::read_dem_section(scenario.dem);
    if (o.seed) in.settings.seed = static_cast<std::uint64_t>(*o.seed);
    if (o.density_scaling) in.settings.density_scaling = *o.density_scaling;
    if (o.time_step_factor) in.settings.time_step_factor = *o.time_step_factor;
    if (!o.model.empty()) in.settings.normal_model = normal_model_flag(o.model);
    if (!o.packing.empty()) in.packing = io::read_packing_csv(o.packing);
    if (!in.fill.particle_count && !in.fill.fill_height && !in.packing)
        throw InputError(fmt::format("{}: [die] needs particle_count or fill_height for a DEM run", o.scenario));
    io::check_cap_against_yield(in.material, o.material, in.die.diameter);
    const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    omp_set_num_threads(threads);

    const std::string dir = o.out_dir;
    std::filesystem::create_directories(dir);
    io::CsvTable curve = io::make_curve_table();
    std::vector<io::PvdEntry> pvd;
    nlohmann::json snapshots = nlohmann::json::array();
    const bool terminal = isatty(fileno(stderr));
    dem::DieObservers obs;
    obs.on_sample = [&](const dem::CurveRow& row) { io::add_curve_row(curve, row); };
    obs.on_snapshot = [&](const std::string& label, const dem::Simulation& sim, const dem::ReferenceBed& ref) {
        const std::size_t index = pvd.size();
        const std::string vtu = fmt::format("particles_{:04d}.vtu", index);
        const dem::ParticleSnapshot s = dem::take_particle_snapshot(sim);
        io::write_particles_vtu(dir + "/" + vtu, s);
        io::write_contacts_csv(dir + fmt::format("/contacts_{:04d}.csv", index), dem::contact_records(sim, ref));
        pvd.push_back({s.time, vtu});
        snapshots.push_back({{"index", index}, {"label", label}, {"time_s", s.time},
                             {"relative_density", s.relative_density}, {"upper_punch_pressure_Pa", s.upper_punch_pressure}});
    };
    obs.on_progress = [&, t_start = std::chrono::steady_clock::now()](double fraction, const dem::BedState& b) {
        if (interrupt_requested()) throw Interrupted("stopped by a signal; partial curve kept as curve.csv.partial");
        if (!terminal) return;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        fmt::print(stderr, "\r  {:5.1f} %  D = {:.4f}  P = {:9.4g} MPa  ETA {:5.0f} s   ", 100.0 * fraction,
                   b.relative_density, b.upper_punch_pressure * 1e-6, eta);
        if (fraction >= 1.0) fmt::print(stderr, "\n");
    };
    obs.on_fill_check = [&](double ratio) {
        if (interrupt_requested()) throw Interrupted("stopped by a signal while filling");
        if (terminal) fmt::print(stderr, "\r  filling: kinetic-energy ratio {:.3e} (settled below {:.1e})   ", ratio,
                                 in.settings.fill.kinetic_ratio);
    };
    dem::DieRunResult result;
    try {
        result = dem::run_die_compaction(in, obs);
    } catch (const std::exception&) {  // interrupted or unstable: keep what was sampled, as .partial
        io::AtomicFile partial(dir + "/curve.csv");
        partial.stream() << curve.to_string();
        partial.commit_partial();
        throw;
    }
    io::write_csv(dir + "/curve.csv", curve);
    io::write_pvd(dir + "/particles.pvd", pvd);
    io::write_packing_csv(dir + "/filled_bed.csv", result.filled_bed);
    io::write_lammps_data(dir + "/filled_bed.lammps", result.filled_bed, in.die.radius(), result.initial.bed_height,
                          in.material.true_density, fmt::format("granpress dem filled bed, {}", scenario.name));
    nlohmann::json inputs = {{"material", o.material}, {"scenario", o.scenario}, {"scenario_name", scenario.name},
                             {"packing", o.packing.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.packing)},
                             {"die_diameter_m", in.die.diameter},
                             {"particle_count", in.fill.particle_count ? nlohmann::json(*in.fill.particle_count) : nlohmann::json(nullptr)},
                             {"target_pressure_Pa", in.protocol.target_pressure ? nlohmann::json(*in.protocol.target_pressure) : nlohmann::json(nullptr)},
                             {"target_density", in.protocol.target_density ? nlohmann::json(*in.protocol.target_density) : nlohmann::json(nullptr)},
                             {"punch_speed_m_per_s", in.protocol.punch_speed},
                             {"unload", in.protocol.unload},
                             {"dwell_s", in.protocol.dwell},
                             {"unloading_end_fraction", unloading_end_fraction}};
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json summary = io::dem_summary(in, result, inputs, threads, total);
    summary["snapshots"] = snapshots;
    summary["files"] = {"curve.csv", "particles.pvd", "particles_NNNN.vtu", "contacts_NNNN.csv", "filled_bed.csv",
                        "filled_bed.lammps", "summary.json"};
    io::write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
    for (const auto& w : result.warnings) fmt::print(stderr, "granpress dem: warning: {}\n", w);
    fmt::print("granpress dem: {} granules, D0 = {:.4f}, Z0 = {:.3f}; peak {:.4g} MPa at D = {:.4f}; ", result.particle_count,
               result.initial.relative_density, result.initial.coordination_number, result.peak_pressure * 1e-6,
               result.peak_density);
    if (result.unloaded) fmt::print("unloaded to D = {:.4f} (elastic recovery {:.4f}); ", result.final_density, result.elastic_recovery);
    fmt::print("{} steps in {:.1f} s; wrote {}/summary.json\n", result.compaction_steps + result.fill.steps, total, dir);
}

void add_dem(CLI::App& app) {
    auto o = std::make_shared<DemOptions>();
    CLI::App* sub = app.add_subcommand("dem", "die compaction by the DEM engine: curve.csv, particles_NNNN.vtu + .pvd, "
                                              "contacts_NNNN.csv, filled_bed.csv/.lammps, summary.json");
    sub->add_option("--material", o->material, "material card (TOML)")->required();
    sub->add_option("--scenario", o->scenario, "scenario card (TOML) with [die], [protocol], [dem]")->required();
    sub->add_option("--out-dir", o->out_dir, "output directory")->required();
    sub->add_option("--threads", o->threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores); the same count "
                                             "gives bitwise the same result")->check(CLI::Range(1, 1024));
    sub->add_option("--packing", o->packing, "start from this packing (CSV x_m, y_m, z_m, radius_m) instead of filling");
    sub->add_option("--seed", o->seed, "overrides [dem] seed");
    sub->add_option("--density-scaling", o->density_scaling, "overrides [dem] density_scaling")->check(CLI::Range(1.0, 1e12));
    sub->add_option("--time-step-factor", o->time_step_factor, "overrides [dem] time_step_factor")->check(CLI::Range(1e-6, 1.0));
    sub->add_option("--model", o->model, "overrides [dem] normal_model")->check(CLI::IsMember(normal_model_choices()));
    sub->callback([o] { run_dem(*o); });
}

}  // namespace granpress::cli::commands
