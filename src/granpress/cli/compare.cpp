// granpress compare: the effective medium against DEM on the same bed (issue 5). The medium
// starts from the DEM packing's state (D0, size distribution, Z0, N(r)), same law and protocol;
// both closures are compared on a common density grid, and the DEM contacts are checked against
// the affine kinematics the medium assumes.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granpress/analysis/comparison.hpp"
#include "granpress/analysis/compaction_summary.hpp"
#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/plot.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::cli::commands {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CompareOptions {
    std::string material, scenario, dem_run, out_dir, closure_file, integrator = "cohortwise";
    int threads = 0;
    bool calibrate = false;
    std::optional<double> start_density;
};

json read_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open (is --dem-run a directory written by granpress dem?)", path));
    try {
        return json::parse(in);
    } catch (const json::exception& e) {
        throw InputError(fmt::format("{}: not valid JSON: {}", path, e.what()));
    }
}

double number(const json& j, const char* key, const std::string& file) {
    if (!j.contains(key) || !j[key].is_number()) throw InputError(fmt::format("{}: missing number '{}'", file, key));
    return j[key].get<double>();
}

// The DEM loading branch (phase "loading") from curve.csv.
analysis::Branch dem_loading_branch(const std::string& path) {
    const io::CsvData csv = io::read_csv(path);
    const auto density = csv.numbers("relative_density"), axial = csv.numbers("upper_punch_pressure_Pa"),
               radial = csv.numbers("die_wall_pressure_Pa"), z = csv.numbers("coordination_number"),
               plastic = csv.numbers("fraction_plastic"), capped = csv.numbers("fraction_capped");
    const int phase = csv.column("phase");
    analysis::Branch b;
    for (std::size_t i = 0; i < density.size(); ++i) {
        if (csv.cells[i][static_cast<std::size_t>(phase)] != "loading") continue;
        if (!b.density.empty() && !(density[i] > b.density.back())) continue;  // keep D strictly increasing
        b.density.push_back(density[i]);
        b.axial.push_back(axial[i]);
        b.radial.push_back(radial[i]);
        b.coordination.push_back(z[i]);
        b.plastic.push_back(plastic[i]);
        b.capped.push_back(capped[i]);
    }
    if (b.density.size() < 3) throw InputError(fmt::format("{}: fewer than 3 loading rows", path));
    return b;
}

analysis::Branch medium_loading_branch(const medium::Curve& c) {
    analysis::Branch b;
    for (const auto& p : c.points) {
        if (p.phase != medium::Phase::load) continue;
        if (!b.density.empty() && !(p.relative_density > b.density.back())) continue;
        b.density.push_back(p.relative_density);
        b.axial.push_back(p.upper_punch_pressure);
        b.radial.push_back(p.radial_pressure);
        b.coordination.push_back(p.coordination_number);
        b.plastic.push_back(p.fraction_plastic);
        b.capped.push_back(p.fraction_capped);
    }
    return b;
}

struct MediumRun {
    std::string closure;
    medium::MediumSettings settings;
    medium::Curve curve;
    analysis::Branch loading;
    double solve_seconds = 0.0;
};

// compare.csv names the medium's columns medium_linear_* and medium_shell_*.
std::string column_prefix(const MediumRun& r) { return r.closure == "linear" ? "linear" : "shell"; }

json errors_json(const std::vector<analysis::RangeError>& errors) {
    json rms, max, points;
    for (const auto& e : errors) {
        rms[e.range.label] = e.points ? json(e.rms) : json(nullptr);
        max[e.range.label] = e.points ? json(e.max) : json(nullptr);
        points[e.range.label] = e.points;
    }
    return {{"rms_relative_error", rms}, {"max_relative_error", max}, {"points", points}};
}

void run(const CompareOptions& o) {
    const io::MaterialCard card = io::load_material_card(o.material);
    const io::ScenarioCard scenario = io::load_scenario_card(o.scenario);
    fs::create_directories(o.out_dir);

    // 1. The DEM reference: an existing run, or a new one in OUT/dem.
    std::string dem_dir = o.dem_run;
    if (dem_dir.empty()) {
        dem_dir = (fs::path(o.out_dir) / "dem").string();
        DemOptions d;
        d.material = o.material;
        d.scenario = o.scenario;
        d.out_dir = dem_dir;
        d.threads = o.threads;
        fmt::print("granpress compare: running DEM into {}\n", dem_dir);
        run_dem(d);
    }
    const std::string summary_path = dem_dir + "/summary.json";
    const json dem = read_json(summary_path);
    const analysis::Branch dem_load = dem_loading_branch(dem_dir + "/curve.csv");
    const double d0 = number(dem, "initial_density", summary_path);
    const double z0 = number(dem, "initial_coordination", summary_path);
    const double peak_pressure = number(dem, "peak_pressure_Pa", summary_path);
    const double dem_seconds = number(dem["timing"], "total_seconds", summary_path);
    const std::string model_name = dem["settings"].value("normal_model", "thornton-ning-capped");

    // 2. The medium from the same state. Linear closure: Z0 measured, k = DEM dZ/dD on loading
    // up to 0.85; neighbour-shell: the measured N(r) of the filled bed (strictly increasing rows).
    // With --start-density the medium starts from the DEM bed at that density instead (Z0 = DEM Z
    // there): the rearrangement below it is left to DEM, which the affine model cannot do
    // (DESIGN 1.6). N(r) is measured on the filled bed only, so that run has the linear closure only.
    medium::MediumSettings base;
    if (scenario.medium) io::read_medium_card(*scenario.medium, base);
    base.model = normal_model_flag(model_name);
    double start_density = d0, start_coordination = z0;
    if (o.start_density) {
        const auto z = analysis::value_at(dem_load, dem_load.coordination, *o.start_density);
        if (!z || *o.start_density <= d0)
            throw InputError(fmt::format("option --start-density: {:g} is not on the DEM loading branch ({:.4f} to {:.4f})",
                                         *o.start_density, d0, dem_load.density.back()));
        start_density = *o.start_density;
        start_coordination = *z;
    }
    base.initial_density = start_density;
    const double dem_slope = analysis::slope_through(start_density, start_coordination, dem_load.density,
                                                     dem_load.coordination, start_density, 0.85);
    medium::MediumSettings linear = base;
    linear.closure.kind = medium::ClosureKind::linear;
    linear.closure.initial_coordination = start_coordination;
    linear.closure.coordination_slope = std::max(0.0, dem_slope);
    medium::MediumSettings shell = base;
    shell.closure.kind = medium::ClosureKind::neighbour_shell;
    for (const auto& row : dem["neighbour_count"]["table"]) {
        const double r = row["r_over_2R"].get<double>(), n = row["all"].get<double>();
        if (shell.closure.table_distance_ratio.empty() ? std::abs(r - 1.0) < 1e-9 : n > shell.closure.table_count.back()) {
            shell.closure.table_distance_ratio.push_back(r);
            shell.closure.table_count.push_back(n);
        }
    }
    if (shell.closure.table_count.size() < 2)
        throw InputError(fmt::format("{}: neighbour_count.table has fewer than two increasing rows", summary_path));

    medium::CurveRequest request;
    // Same protocol: to the DEM's peak pressure, or to its peak density when the scenario loads to a density.
    if (scenario.protocol.target_density) request.target_density = number(dem, "max_relative_density", summary_path);
    else request.target_pressure = peak_pressure;
    request.unload = true;
    request.points = 200;
    request.die.die_diameter = scenario.die.diameter;
    request.die.initial_height = number(dem, "initial_height_m", summary_path) * d0 / start_density;
    request.die.wall_friction = card.material.wall_friction;
    const medium::IntegratorKind kind = integrator_flag(o.integrator);
    std::vector<MediumRun> runs{{"linear", linear, {}, {}, 0.0}};
    if (!o.start_density) runs.push_back({"neighbour-shell", shell, {}, {}, 0.0});
    if (!o.closure_file.empty()) {
        // A closure calibrated on another bed (compare --calibrate there): only the state of this
        // bed (D0, its die and size distribution) comes from this run, the contacts from the file.
        medium::MediumSettings calibrated = base;
        io::read_closure_file(o.closure_file, calibrated);
        const bool is_linear = calibrated.closure.kind == medium::ClosureKind::linear;
        if (o.start_density) {
            // The file's Z0 holds at its own start density: the two must be the same.
            if (!is_linear) throw InputError("option --closure-file: with --start-density, the closure must be linear");
            if (std::abs(calibrated.initial_density - start_density) > 1e-6)
                throw InputError(fmt::format("option --closure-file: {} gives Z0 at D = {:.6g}; use --start-density {:.6g}",
                                             o.closure_file, calibrated.initial_density, calibrated.initial_density));
        }
        calibrated.initial_density = start_density;
        runs = {{is_linear ? "linear" : "neighbour-shell", calibrated, {}, {}, 0.0}};
    }
    for (MediumRun& r : runs) {
        const auto model = medium::build_medium_model(card.material, r.settings);
        const auto start = std::chrono::steady_clock::now();
        r.curve = medium::run_curve(model, request, kind);
        r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        r.loading = medium_loading_branch(r.curve);
    }

    // 3. Common density grid over the DEM loading branch.
    const double grid_from = dem_load.density.front(), grid_to = dem_load.density.back();
    std::vector<double> grid;
    for (int i = 0; i <= 300; ++i) grid.push_back(grid_from + (grid_to - grid_from) * i / 300.0);
    auto sample = [&](const analysis::Branch& b, const std::vector<double>& y) {
        std::vector<std::optional<double>> out;
        for (double d : grid) out.push_back(analysis::value_at(b, y, d));
        return out;
    };
    const auto ranges = analysis::comparison_ranges(d0, grid_to);
    io::CsvTable table{{"relative_density", "dem_axial_pressure_Pa", "dem_radial_pressure_Pa", "dem_coordination_number",
                        "dem_fraction_plastic", "dem_fraction_capped"}, {}};
    for (const auto& r : runs)
        for (const char* q : {"axial_pressure_Pa", "radial_pressure_Pa", "coordination_number", "fraction_plastic",
                              "fraction_capped", "axial_relative_difference", "radial_relative_difference"})
            table.header.push_back(fmt::format("medium_{}_{}", column_prefix(r), q));
    const auto dem_axial = sample(dem_load, dem_load.axial), dem_radial = sample(dem_load, dem_load.radial),
               dem_z = sample(dem_load, dem_load.coordination), dem_plastic = sample(dem_load, dem_load.plastic),
               dem_capped = sample(dem_load, dem_load.capped);
    std::vector<std::vector<std::optional<double>>> columns{dem_axial, dem_radial, dem_z, dem_plastic, dem_capped};
    json metrics;
    const double floor = 1e-3 * peak_pressure;  // relative errors of near-zero pressures say nothing
    for (const auto& r : runs) {
        const auto axial = sample(r.loading, r.loading.axial), radial = sample(r.loading, r.loading.radial),
                   z = sample(r.loading, r.loading.coordination);
        std::vector<std::optional<double>> axial_diff, radial_diff;
        for (std::size_t i = 0; i < grid.size(); ++i) {
            axial_diff.push_back(axial[i] && dem_axial[i] && *dem_axial[i] > floor
                                     ? std::optional<double>((*axial[i] - *dem_axial[i]) / *dem_axial[i]) : std::nullopt);
            radial_diff.push_back(radial[i] && dem_radial[i] && *dem_radial[i] > floor
                                      ? std::optional<double>((*radial[i] - *dem_radial[i]) / *dem_radial[i]) : std::nullopt);
        }
        for (const auto& c : {axial, radial, z, sample(r.loading, r.loading.plastic), sample(r.loading, r.loading.capped),
                              axial_diff, radial_diff})
            columns.push_back(c);
        json& m = metrics["closures"][r.closure];
        m["axial_pressure"] = errors_json(analysis::relative_errors(grid, dem_axial, axial, ranges, floor));
        m["radial_pressure"] = errors_json(analysis::relative_errors(grid, dem_radial, radial, ranges, floor));
        m["coordination_number"] = errors_json(analysis::relative_errors(grid, dem_z, z, ranges, 0.0));
        m["elastic_recovery"] = analysis::elastic_recovery(r.curve.peak_stretch, r.curve.unload_end_stretch);
        m["solve_seconds"] = r.solve_seconds;
        m["speed_up_over_dem"] = dem_seconds / r.solve_seconds;
        m["max_relative_density"] = r.loading.density.empty() ? 0.0 : r.loading.density.back();
        m["contact_formation_rate"] = analysis::slope_through(d0, r.settings.closure.initial_coordination,
                                                              r.loading.density, r.loading.coordination, d0, 0.85);
    }
    for (std::size_t i = 0; i < grid.size(); ++i) {
        std::vector<io::CsvCell> row{grid[i]};
        for (const auto& c : columns) row.push_back(c[i] ? io::CsvCell(*c[i]) : io::CsvCell(std::string()));
        table.add_row(row);
    }
    const std::string compare_csv = (fs::path(o.out_dir) / "compare.csv").string();
    io::write_csv(compare_csv, table);

    // 4. Contacts: mean DEM overlap against the affine prediction, by initial orientation.
    std::vector<double> radius;
    {
        const io::CsvData bed = io::read_csv(dem_dir + "/filled_bed.csv");
        radius = bed.numbers("radius_m");
    }
    io::CsvTable affinity{{"relative_density", "cos_theta0_from", "cos_theta0_to", "contacts", "mean_dem_overlap_m",
                           "mean_affine_overlap_m", "dem_to_affine_ratio"}, {}};
    for (const auto& snap : dem["snapshots"]) {
        const std::string label = snap.value("label", "");
        if (label == "fill") continue;
        const std::string file = fmt::format("{}/contacts_{:04d}.csv", dem_dir, snap["index"].get<int>());
        if (!fs::exists(file)) continue;
        const io::CsvData csv = io::read_csv(file);
        const auto first = csv.numbers("first_id"), cos0 = csv.numbers("initial_cos_theta"),
                   r0 = csv.numbers("initial_distance_m"), overlap = csv.numbers("overlap_m");
        const int wall = csv.column("wall"), second = csv.column("second_id");
        std::vector<analysis::ContactSample> samples;
        for (std::size_t i = 0; i < first.size(); ++i) {
            if (csv.cells[i][static_cast<std::size_t>(wall)] != "none") continue;
            const auto a = static_cast<std::size_t>(first[i]);
            const auto b = static_cast<std::size_t>(std::stol(csv.cells[i][static_cast<std::size_t>(second)]));
            if (a >= radius.size() || b >= radius.size()) throw InputError(fmt::format("{}:{}: particle id beyond filled_bed.csv", file, i + 2));
            samples.push_back({cos0[i], r0[i], radius[a] + radius[b], overlap[i]});
        }
        const double density = snap["relative_density"].get<double>();
            const double stretch = d0 / density;  // H/H0 (the die's area is fixed)
        for (const auto& bin : analysis::non_affinity(samples, stretch, 10)) {
            affinity.add_row({density, bin.cos_from, bin.cos_to, static_cast<long>(bin.contacts), bin.mean_overlap,
                              bin.mean_affine_overlap,
                              bin.mean_affine_overlap != 0.0 ? io::CsvCell(bin.mean_overlap / bin.mean_affine_overlap)
                                                             : io::CsvCell(std::string())});
        }
    }
    const std::string affinity_csv = (fs::path(o.out_dir) / "non_affinity.csv").string();
    io::write_csv(affinity_csv, affinity);

    metrics["dem"] = {{"run", dem_dir},
                      {"initial_density", d0},
                      {"initial_coordination", z0},
                      {"contact_formation_rate", dem_slope},
                      {"elastic_recovery", dem.value("elastic_recovery", 0.0)},
                      {"max_relative_density", dem.value("max_relative_density", 0.0)},
                      {"total_seconds", dem_seconds}};
    metrics["model"] = model_name;
    metrics["density_ranges"] = json::array();
    for (const auto& r : ranges) metrics["density_ranges"].push_back({{"label", r.label}, {"from", r.from}, {"to", r.to}});
    metrics["notes"] = {"relative error = (medium - DEM)/DEM on the DEM loading branch; pressures below 1e-3 of the peak are skipped",
                        "axial pressure: upper punch; radial: die wall; both solvers use the same Janssen column and 1e-4 unloading end"};
    // Headline keys (issue 5): the DEM-measured N(r) closure (the linear one with --start-density).
    const std::string headline = runs.back().closure;
    metrics["headline_closure"] = headline;
    for (const char* q : {"axial_pressure", "radial_pressure", "coordination_number"}) metrics[q] = metrics["closures"][headline][q];
    metrics["medium_start_density"] = start_density;
    metrics["closure_source"] = o.closure_file.empty() ? json("this DEM run") : json(o.closure_file);
    io::write_file_atomically((fs::path(o.out_dir) / "metrics.json").string(), metrics.dump(2) + "\n");

    if (o.calibrate) {
        // The DEM-measured closure as a [medium] card that `granpress curve --scenario` (or
        // --closure-file) reads: the N(r) table beside it.
        io::CsvTable n{{"distance_ratio", "neighbour_count"}, {}};
        for (std::size_t i = 0; i < shell.closure.table_count.size(); ++i)
            n.add_row({shell.closure.table_distance_ratio[i], shell.closure.table_count[i]});
        io::write_csv((fs::path(o.out_dir) / "neighbour_count.csv").string(), n);
        io::write_file_atomically(
            (fs::path(o.out_dir) / "closure.toml").string(),
            fmt::format("# DEM-measured closure from {} (granpress compare --calibrate): N(r) of the filled bed\n"
                        "[medium]\ninitial_density = {:.6g}\nclosure = \"neighbour-shell\"\nneighbour_shell_table = "
                        "\"neighbour_count.csv\"\n",
                        dem_dir, d0));
        io::write_file_atomically(
            (fs::path(o.out_dir) / "closure-linear.toml").string(),
            fmt::format("# DEM-measured closure from {} (granpress compare --calibrate): Z of the DEM bed at the\n"
                        "# medium's start density and the DEM's dZ/dD on loading from there up to D = 0.85\n"
                        "[medium]\ninitial_density = {:.6g}\nclosure = \"linear\"\ninitial_coordination = {:.6g}\n"
                        "coordination_slope = {:.6g}\n",
                        dem_dir, start_density, start_coordination, std::max(0.0, dem_slope)));
    }

    auto plot_closures = [&](const std::string& png, const std::string& title, const std::string& ylabel,
                             const std::string& quantity, double scale) {
        io::PlotSpec spec{(fs::path(o.out_dir) / png).string(), title, "relative density D", ylabel, {}, false};
        spec.series.push_back({compare_csv, "relative_density", "dem_" + quantity, "DEM", 1.0, scale, "", ""});
        const std::string source = o.closure_file.empty() ? "DEM" : "calibrated";
        for (const auto& r : runs)
            spec.series.push_back({compare_csv, "relative_density", fmt::format("medium_{}_{}", column_prefix(r), quantity),
                                   r.closure == "linear" ? fmt::format("medium, {} linear Z(D)", source)
                                                         : fmt::format("medium, {} N(r)", source),
                                   1.0, scale, "", ""});
        io::plot_png(spec);
    };
    plot_closures("pressure.png", fmt::format("{}: upper-punch pressure, {}", card.material.name, model_name),
                  "pressure (MPa)", "axial_pressure_Pa", 1e-6);
    plot_closures("coordination.png", "coordination number Z(D)", "Z", "coordination_number", 1.0);

    fmt::print("granpress compare: {} on {}, law {}; DEM D0 = {:.4f}, Z0 = {:.3f}; medium from D = {:.4f} with Z = {:.3f}, "
               "dZ/dD = {:.2f}\n",
               card.material.name, scenario.name, model_name, d0, z0, start_density, start_coordination, dem_slope);
    for (const auto& r : runs) {
        const json& m = metrics["closures"][r.closure];
        fmt::print("  {:<16} axial RMS rel. error:", r.closure);
        for (const auto& range : ranges) {
            const json& v = m["axial_pressure"]["rms_relative_error"][range.label];
            fmt::print("  [{}] {}", range.label, v.is_null() ? std::string("n/a") : fmt::format("{:.3f}", v.get<double>()));
        }
        fmt::print(";  solve {:.3f} s, speed-up {:.3g}x\n", r.solve_seconds, m["speed_up_over_dem"].get<double>());
    }
    fmt::print("  wrote {}/compare.csv, metrics.json, non_affinity.csv, pressure.png, coordination.png\n", o.out_dir);
}

}  // namespace

void add_compare(CLI::App& app) {
    auto o = std::make_shared<CompareOptions>();
    CLI::App* sub = app.add_subcommand("compare", "effective medium against DEM on the same bed");
    sub->add_option("--material", o->material, "material card")->required();
    sub->add_option("--scenario", o->scenario, "scenario card (die, protocol, [dem], [medium])")->required();
    sub->add_option("--dem-run", o->dem_run, "an existing `granpress dem` output directory (default: run DEM)");
    sub->add_option("--out-dir", o->out_dir, "output directory")->required();
    sub->add_option("--integrator", o->integrator, "medium solver (default cohortwise; cvode and odeint integrate the same curve, slower)")
        ->check(CLI::IsMember({"cohortwise", "cvode", "odeint"}));
    sub->add_option("--threads", o->threads, "DEM threads (default: all)");
    sub->add_option("--start-density", o->start_density,
                    "start the medium from the DEM bed at this density (after rearrangement; linear closure only)");
    sub->add_flag("--calibrate", o->calibrate,
                  "write the DEM-measured closures (closure.toml + neighbour_count.csv, closure-linear.toml)");
    sub->add_option("--closure-file", o->closure_file,
                    "run the medium with this closure (from --calibrate on another bed) instead of this run's")
        ->check(CLI::ExistingFile);
    sub->callback([o] { run(*o); });
}

}  // namespace granpress::cli::commands
