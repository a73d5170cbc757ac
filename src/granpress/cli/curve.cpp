// granpress curve: the effective-medium compression curve of a die-compacted bed (issue 3,
// DESIGN 1.6). Cards first, flags override them; CSV, JSON summary and plot on request.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/curve_output.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/plot.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/medium/curve.hpp"

namespace granpress::cli::commands {
namespace {

struct CurveOptions {
    std::string material, scenario, closure_file, to_pressure, radius, out, plot, json;
    std::string model = "thornton-ning-capped", closure, integrator = "cohortwise";
    std::optional<double> to_density, initial_density, initial_coordination, coordination_slope;
    std::optional<int> orientation_nodes, gap_nodes, size_classes;
    bool unload = false, no_unload = false, reload = false, no_reload = false;
    int points = 100;
};

medium::MediumSettings settings_from(const CurveOptions& o, const std::optional<io::ScenarioCard>& scenario) {
    medium::MediumSettings s;
    if (scenario && scenario->medium) io::read_medium_card(*scenario->medium, s);
    if (!o.closure_file.empty()) io::read_closure_file(o.closure_file, s);  // e.g. of `compare --calibrate`
    if (!o.closure.empty())
        s.closure.kind = o.closure == "linear" ? medium::ClosureKind::linear : medium::ClosureKind::neighbour_shell;
    if (o.initial_density) s.initial_density = *o.initial_density;
    if (o.initial_coordination) s.closure.initial_coordination = *o.initial_coordination;
    if (o.coordination_slope) s.closure.coordination_slope = *o.coordination_slope;
    if (o.orientation_nodes) s.orientation_nodes = *o.orientation_nodes;
    if (o.gap_nodes) s.gap_nodes = *o.gap_nodes;
    if (o.size_classes) s.size_classes = *o.size_classes;
    if (s.closure.kind == medium::ClosureKind::neighbour_shell && s.closure.table_count.empty() &&
        !(s.closure.shell_amplitude > 0.0))
        throw InputError("--closure neighbour-shell needs neighbour_shell_amplitude or neighbour_shell_table in the "
                         "scenario's [medium] section");
    return s;
}

void run(const CurveOptions& o) {
    const io::MaterialCard card = io::load_material_card(o.material);
    Material material = card.material;
    if (!o.radius.empty()) {  // one size: a monodisperse bed
        const double radius = quantity_flag("--radius", o.radius, dim::length);
        if (!(radius > 0.0)) throw InputError("option --radius: must be positive");
        material.size = SizeDistribution{};
        material.size.diameter = 2.0 * radius;
        io::check_cap_against_yield(material, o.material);
    }
    std::optional<io::ScenarioCard> scenario;
    if (!o.scenario.empty()) scenario = io::load_scenario_card(o.scenario);
    const medium::MediumSettings base = settings_from(o, scenario);

    medium::CurveRequest request;
    if (!o.to_pressure.empty()) request.target_pressure = quantity_flag("--to-pressure", o.to_pressure, dim::pressure);
    else if (o.to_density) request.target_density = *o.to_density;
    else if (scenario) {
        request.target_pressure = scenario->protocol.target_pressure;
        request.target_density = scenario->protocol.target_density;
    }
    if (!request.target_pressure && !request.target_density)
        throw InputError("give --to-pressure (e.g. \"200 MPa\") or --to-density, or a --scenario with a target");
    if (request.target_pressure && !(*request.target_pressure > 0.0))
        throw InputError("option --to-pressure: must be positive");
    request.unload = o.unload || (!o.no_unload && scenario && scenario->protocol.unload);
    request.reload = o.reload || (!o.no_reload && scenario && scenario->protocol.reload);
    if (request.reload && !request.unload) throw InputError("--reload needs --unload");
    request.points = o.points;

    std::vector<std::string> model_names;
    if (o.model == "both") model_names = {"thornton-ning-capped", "thornton-ning"};
    else model_names = {o.model};
    const medium::IntegratorKind kind = integrator_flag(o.integrator);

    std::vector<medium::Curve> curves;
    std::vector<double> solve_seconds;
    std::vector<std::size_t> cohorts;
    int orientation_nodes = 0;  // as the model resolved them (0 in the settings: automatic)
    nlohmann::json die_json = nullptr;
    for (const std::string& name : model_names) {
        medium::MediumSettings s = base;
        s.model = normal_model_flag(name);
        const medium::MediumModel model = medium::build_medium_model(material, s);
        orientation_nodes = model.settings.orientation_nodes;
        if (scenario && scenario->die.diameter > 0.0) {
            io::check_cap_against_yield(material, o.scenario, scenario->die.diameter);
            request.die = medium::die_column(scenario->die, scenario->fill, material.wall_friction, s.initial_density,
                                             model.mean_particle_volume);
            if (request.die.die_diameter > 0.0)
                die_json = {{"diameter_m", request.die.die_diameter}, {"initial_height_m", request.die.initial_height},
                            {"wall_friction", request.die.wall_friction},
                            {"note", "Janssen slice column; the medium state is the column mean (DESIGN 1.6)"}};
        }
        auto start = std::chrono::steady_clock::now();
        std::string fallback;
        try {
            curves.push_back(medium::run_curve(model, request, kind));
        } catch (const InputError& e) {
            // --model both: the original (uncapped) law often cannot reach the capped model's
            // pressure at all; compare it at the capped curve's peak density instead.
            if (curves.empty() || !request.target_pressure) throw;
            medium::CurveRequest by_density = request;
            by_density.target_pressure.reset();
            double peak_density = 0.0;
            for (const auto& p : curves.front().points) peak_density = std::max(peak_density, p.relative_density);
            by_density.target_density = peak_density;
            fallback = fmt::format("{} ({}); loaded to the capped model's peak density {:.4f} instead", e.what(), name,
                                   peak_density);
            start = std::chrono::steady_clock::now();
            curves.push_back(medium::run_curve(model, by_density, kind));
        }
        if (!fallback.empty()) curves.back().warnings.push_back(fallback);
        solve_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        cohorts.push_back(model.cohorts.size());
    }

    std::vector<io::LabelledCurve> labelled;
    for (std::size_t i = 0; i < curves.size(); ++i) labelled.push_back({model_names[i], &curves[i]});
    const io::CsvTable table = io::curve_table(labelled);
    if (!o.out.empty()) io::write_csv(o.out, table);

    const double initial_density = base.initial_density;
    auto summary_of = [&](std::size_t i) {
        nlohmann::json j = io::curve_summary(curves[i], initial_density, material.yield_pressure);
        j["timing"] = {{"solve_seconds", solve_seconds[i]}};
        j["cohorts"] = cohorts[i];
        return j;
    };
    nlohmann::json summary = summary_of(0);
    summary["version"] = GRANPRESS_VERSION;
    summary["command"] = "curve";
    summary["inputs"] = {
        {"material", o.material},
        {"material_name", material.name},
        {"scenario", o.scenario.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.scenario)},
        {"model", o.model},
        {"closure", base.closure.kind == medium::ClosureKind::linear ? "linear" : "neighbour-shell"},
        {"integrator", o.integrator},
        {"initial_density", base.initial_density},
        {"initial_coordination", base.closure.initial_coordination},
        {"coordination_slope", base.closure.coordination_slope},
        {"orientation_nodes", orientation_nodes},
        {"gap_nodes", base.gap_nodes},
        {"size_classes", o.radius.empty() ? base.size_classes : 1},
        {"radius_m", o.radius.empty() ? nlohmann::json(nullptr) : nlohmann::json(0.5 * material.size.diameter)},
        {"target_pressure_Pa", request.target_pressure ? nlohmann::json(*request.target_pressure) : nlohmann::json(nullptr)},
        {"target_density", request.target_density ? nlohmann::json(*request.target_density) : nlohmann::json(nullptr)},
        {"unload", request.unload},
        {"reload", request.reload},
        {"points", request.points},
        {"relative_tolerance", request.relative_tolerance},
        {"die", die_json}};
    summary["notes"] = {"rate-independent model: dwell and punch speed change nothing (DESIGN 1.6)",
                        "unloading ends when the upper-punch pressure falls below 1e-4 of its peak"};
    if (scenario && scenario->protocol.dwell > 0.0)
        summary["warnings"].push_back("the scenario's dwell is ignored: the effective medium is rate-independent");
    for (std::size_t i = 1; i < curves.size(); ++i) summary["comparison"][model_names[i]] = summary_of(i);
    if (!o.json.empty()) io::write_file_atomically(o.json, summary.dump(2) + "\n");

    if (!o.plot.empty()) {
        if (o.out.empty()) throw InputError("option --plot needs --out (the plot reads the CSV)");
        io::PlotSpec spec{o.plot, fmt::format("{}: effective medium, {}", material.name, o.model), "relative density D",
                          "upper-punch pressure (MPa)", {}, false};
        for (const std::string& name : model_names)
            for (const char* phase : {"load", "unload", "reload"}) {
                if (std::string(phase) == "unload" && !request.unload) continue;
                if (std::string(phase) == "reload" && !request.reload) continue;
                spec.series.push_back({o.out, "relative_density", "upper_punch_pressure_Pa",
                                       fmt::format("{} {}", name, phase), 1.0, 1e-6, "series", name + ":" + phase});
            }
        io::plot_png(spec);
    }

    if (o.out.empty() && o.json.empty()) {  // nothing to write: the table goes to standard output
        io::write_csv("-", table);
        return;
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const medium::Curve& c = curves[i];
        const nlohmann::json s = i == 0 ? summary : summary["comparison"][model_names[i]];
        fmt::print("granpress curve: {} ({}), model {}, {} solver, {} cohorts\n", material.name, o.material,
                   model_names[i], c.stats.name, cohorts[i]);
        fmt::print("  {:>8}  {:>7}  {:>12}  {:>12}  {:>7}  {:>8}  {:>8}  {:>9}\n", "phase", "D", "P_upper_MPa",
                   "P_radial_MPa", "Z", "plastic", "capped", "separated");
        const std::size_t stride = std::max<std::size_t>(1, c.points.size() / 12);
        for (std::size_t k = 0; k < c.points.size(); ++k) {
            if (k % stride && k + 1 != c.points.size() && !(k > 0 && c.points[k].phase != c.points[k - 1].phase)) continue;
            const medium::CurvePoint& p = c.points[k];
            fmt::print("  {:>8}  {:7.4f}  {:12.4f}  {:12.4f}  {:7.3f}  {:8.3f}  {:8.3f}  {:9.3f}\n",
                       medium::phase_name(p.phase), p.relative_density, p.upper_punch_pressure * 1e-6,
                       p.radial_pressure * 1e-6, p.coordination_number, p.fraction_plastic, p.fraction_capped,
                       p.fraction_separated);
        }
        fmt::print("  (Z: contacts formed per granule, touching or not; plastic, capped, separated: fractions of them)\n");
        fmt::print("  max D {:.4f}; in-die elastic recovery {:.4f}", s["max_relative_density"].get<double>(),
                   s["elastic_recovery"].get<double>());
        if (!s["heckel"]["yield_pressure_Pa"].is_null())
            fmt::print("; Heckel Py {:.1f} MPa (fit {:.0f}–{:.0f} MPa; contact Py {:.0f} MPa)",
                       s["heckel"]["yield_pressure_Pa"].get<double>() * 1e-6,
                       s["heckel"]["fit_range_Pa"][0].get<double>() * 1e-6,
                       s["heckel"]["fit_range_Pa"][1].get<double>() * 1e-6, material.yield_pressure * 1e-6);
        if (!s["kawakita"]["a"].is_null())
            fmt::print("; Kawakita a {:.4f}, 1/b {:.2f} MPa", s["kawakita"]["a"].get<double>(),
                       s["kawakita"]["one_over_b_Pa"].get<double>() * 1e-6);
        fmt::print("\n  solve {:.3f} ms, {} steps, {} events\n", solve_seconds[i] * 1e3, c.stats.steps, c.stats.events);
        for (const std::string& w : c.warnings) fmt::print("  warning: {}\n", w);
    }
    if (!o.out.empty()) fmt::print("  wrote {}\n", o.out);
    if (!o.json.empty()) fmt::print("  wrote {}\n", o.json);
    if (!o.plot.empty()) fmt::print("  wrote {}\n", o.plot);
}

}  // namespace

void add_curve(CLI::App& app) {
    auto o = std::make_shared<CurveOptions>();
    CLI::App* sub = app.add_subcommand("curve", "effective-medium pressure–density curve of a die-compacted bed "
                                                "(DESIGN 1.6); flags override the cards");
    sub->add_option("--material", o->material, "material card (TOML)")->required();
    sub->add_option("--scenario", o->scenario, "scenario card (TOML): [die], [protocol], [medium]");
    sub->add_option("--closure-file", o->closure_file,
                    "[medium] keys that override the scenario's, e.g. closure.toml of `compare --calibrate`");
    auto* pressure = sub->add_option("--to-pressure", o->to_pressure, "load to this upper-punch pressure, e.g. \"200 MPa\"");
    sub->add_option("--to-density", o->to_density, "load to this relative density")->excludes(pressure)
        ->check(CLI::Range(0.0, 2.0));
    auto* unload = sub->add_flag("--unload", o->unload, "unload after loading (until 1e-4 of the peak pressure)");
    sub->add_flag("--no-unload", o->no_unload, "do not unload (overrides the scenario)")->excludes(unload);
    auto* reload = sub->add_flag("--reload", o->reload, "reload to the target after unloading");
    sub->add_flag("--no-reload", o->no_reload, "do not reload (overrides the scenario)")->excludes(reload);
    std::vector<std::string> models = normal_model_choices();
    models.push_back("both");
    sub->add_option("--model", o->model, "normal law (both: capped and original)")->check(CLI::IsMember(models));
    sub->add_option("--closure", o->closure, "coordination closure")->check(CLI::IsMember({"linear", "neighbour-shell"}));
    sub->add_option("--integrator", o->integrator, integrator_help("medium solver"))
        ->check(CLI::IsMember({"cohortwise", "cvode", "odeint", "algebraic"}));
    sub->add_option("--points", o->points, "output points per phase")->check(CLI::Range(2, 100000));
    sub->add_option("--radius", o->radius, "one granule radius with units (a monodisperse bed), e.g. \"200 um\"");
    sub->add_option("--initial-density", o->initial_density, "D0")->check(CLI::Range(0.01, 0.99));
    sub->add_option("--initial-coordination", o->initial_coordination, "Z0")->check(CLI::Range(0.1, 14.0));
    sub->add_option("--coordination-slope", o->coordination_slope, "k = dZ/dD of the linear closure")
        ->check(CLI::Range(0.0, 100.0));
    sub->add_option("--orientation-nodes", o->orientation_nodes, "Gauss–Legendre nodes in u, cos θ0 = 1 − (1 − u)² (default: 20, or 40 for one size)")->check(CLI::Range(2, 1024));
    sub->add_option("--gap-nodes", o->gap_nodes, "birth / gap nodes of the closure")->check(CLI::Range(1, 1024));
    sub->add_option("--size-classes", o->size_classes, "quadrature nodes per contact end's size (n² pair types per component with sieve limits)")->check(CLI::Range(1, 64));
    sub->add_option("--out", o->out, "CSV of the curve");
    sub->add_option("--plot", o->plot, "PNG plot of pressure against density (needs --out)");
    sub->add_option("--json", o->json, "JSON summary");
    sub->callback([o] { run(*o); });
}

}  // namespace granpress::cli::commands
