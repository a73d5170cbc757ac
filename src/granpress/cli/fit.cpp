// granpress fit: granule parameters from measured data (issue 6).
//   fit single-granule: E and Py from one granule compressed between two platens.
//   fit bed: free parameters from a measured bed profile, the effective medium as forward model.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granpress/analysis/bed_fit.hpp"
#include "granpress/analysis/single_granule_fit.hpp"
#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/io/plot.hpp"

namespace granpress::cli::commands {
namespace {

struct SingleGranuleOptions {
    std::string data, material, radius, model = "thornton-ning-capped", json, out, plot;
};

// JSON keys carry the card's names with SI units (issue 6).
const char* json_key(const std::string& parameter) {
    if (parameter == "young_modulus") return "young_modulus_Pa";
    if (parameter == "yield_pressure") return "yield_pressure_Pa";
    return "max_plastic_indentation_ratio";
}

void run_single_granule(const SingleGranuleOptions& o) {
    const io::MaterialCard card = io::load_material_card(o.material);
    const double radius = o.radius.empty() ? representative_radius(card.material)
                                           : quantity_flag("--radius", o.radius, dim::length);
    const io::CsvData data = io::read_csv(o.data);
    const analysis::PlatenTest test{data.numbers("displacement_m"), data.numbers("force_N")};
    const NormalModel model = normal_model_flag(o.model);
    const auto fit = analysis::fit_single_granule(card.material, radius, model, test);
    if (!fit.converged)
        throw NumericalError(fmt::format("single-granule fit did not converge after {} iterations: {} (check the "
                                         "data and the card's start values)", fit.iterations, fit.message));

    fmt::print("granpress fit single-granule: {} ({} points), R = {:.1f} um, law {}\n", o.data, test.force.size(),
               radius * 1e6, o.model);
    nlohmann::json summary;
    summary["inputs"] = {{"data", o.data}, {"material", o.material}, {"radius_m", radius}, {"model", o.model}};
    Material fitted = card.material;
    for (const auto& p : fit.parameters) {
        fmt::print("  {:<16} {:12.5g} Pa   95% CI [{:.5g}, {:.5g}]\n", p.name, p.value, p.lower, p.upper);
        summary[json_key(p.name)] = p.value;
        summary["confidence_interval_95"][json_key(p.name)] = {p.lower, p.upper};
        if (p.name == "young_modulus") fitted.young_modulus = p.value;
        if (p.name == "yield_pressure") fitted.yield_pressure = p.value;
    }
    fmt::print("  rms residual {:.3g} of the peak force, {} iterations\n", fit.rms_residual, fit.iterations);
    summary["residual"] = {{"rms_relative_to_peak_force", fit.rms_residual}, {"iterations", fit.iterations}};
    if (!o.json.empty()) io::write_file_atomically(o.json, summary.dump(2) + "\n");

    if (!o.out.empty() || !o.plot.empty()) {
        const std::string csv = o.out.empty() ? o.plot + ".csv" : o.out;
        const auto model_force = analysis::platen_force(fitted, radius, model, test.displacement);
        io::CsvTable table{{"displacement_m", "force_N", "fitted_force_N"}, {}};
        for (std::size_t i = 0; i < model_force.size(); ++i)
            table.add_row({test.displacement[i], test.force[i], model_force[i]});
        io::write_csv(csv, table);
        if (!o.plot.empty())
            io::plot_png({o.plot, "single-granule compression: data and fitted law", "platen displacement (um)",
                          "force (mN)",
                          {{csv, "displacement_m", "force_N", "measured", 1e6, 1e3, "", ""},
                           {csv, "displacement_m", "fitted_force_N", "fitted", 1e6, 1e3, "", ""}},
                          false});
    }
}

struct BedOptions {
    std::string data, material, scenario, free = "Py", integrator = "cohortwise", json, out, plot;
    int points = 400;
};

std::vector<std::string> free_parameters(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = list.find(',', start);
        std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        if (name == "Py") out.emplace_back("yield_pressure");
        else if (name == "kappa_e") out.emplace_back("max_plastic_indentation_ratio");
        else if (name == "E") out.emplace_back("young_modulus");
        else throw InputError(fmt::format("option --free: unknown parameter \"{}\" (allowed: Py, kappa_e, E)", name));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

void run_bed(const BedOptions& o) {
    const io::MaterialCard card = io::load_material_card(o.material);
    analysis::BedFitSetup setup;
    setup.start = card.material;
    setup.free = free_parameters(o.free);
    setup.request.points = o.points;
    setup.integrator = integrator_flag(o.integrator);
    if (!o.scenario.empty()) {
        const io::ScenarioCard scenario = io::load_scenario_card(o.scenario);
        if (scenario.medium) io::read_medium_card(*scenario.medium, setup.settings);
    }
    const io::CsvData data = io::read_csv(o.data);
    analysis::BedProfile profile{data.numbers("relative_density"), data.numbers("axial_pressure_Pa"), {}};
    const int phase = data.column("phase");
    for (std::size_t i = 0; i < profile.relative_density.size(); ++i) {
        const std::string p = phase < 0 ? "load" : data.cells[i][static_cast<std::size_t>(phase)];
        if (p != "load" && p != "unload")
            throw InputError(fmt::format("{}:{}: phase \"{}\" is not load or unload", o.data, i + 2, p));
        profile.unloading.push_back(p == "unload");
    }
    const auto fit = analysis::fit_bed(setup, profile);
    if (!fit.converged)
        throw NumericalError(fmt::format("bed fit did not converge after {} iterations: {}", fit.iterations, fit.message));

    fmt::print("granpress fit bed: {} ({} points), forward model: effective medium ({})\n", o.data,
               profile.relative_density.size(), o.integrator);
    nlohmann::json summary;
    summary["inputs"] = {{"data", o.data}, {"material", o.material}, {"scenario", o.scenario}, {"free", o.free},
                         {"integrator", o.integrator}};
    Material fitted = card.material;
    for (const auto& p : fit.parameters) {
        fmt::print("  {:<30} {:12.5g}   95% CI [{:.5g}, {:.5g}]\n", p.name, p.value, p.lower, p.upper);
        summary[json_key(p.name)] = p.value;
        summary["confidence_interval_95"][json_key(p.name)] = {p.lower, p.upper};
        analysis::set_parameter(fitted, p.name, p.value);
    }
    fmt::print("  rms density residual {:.3g}, {} iterations\n", fit.rms_residual, fit.iterations);
    summary["residual"] = {{"rms_relative_density", fit.rms_residual}, {"iterations", fit.iterations}};
    if (!o.json.empty()) io::write_file_atomically(o.json, summary.dump(2) + "\n");

    if (!o.out.empty() || !o.plot.empty()) {
        const std::string csv = o.out.empty() ? o.plot + ".csv" : o.out;
        const bool unload = std::find(profile.unloading.begin(), profile.unloading.end(), true) != profile.unloading.end();
        const double peak = *std::max_element(profile.axial_pressure.begin(), profile.axial_pressure.end());
        const medium::Curve curve = analysis::bed_curve(fitted, setup, peak, unload);
        io::CsvTable table{{"relative_density", "axial_pressure_Pa", "series"}, {}};
        for (std::size_t i = 0; i < profile.relative_density.size(); ++i)
            table.add_row({profile.relative_density[i], profile.axial_pressure[i], std::string("measured")});
        for (const auto& p : curve.points)
            table.add_row({p.relative_density, p.upper_punch_pressure, std::string("fitted")});
        io::write_csv(csv, table);
        if (!o.plot.empty())
            io::plot_png({o.plot, "bed compression: measured and fitted effective medium", "relative density D",
                          "upper-punch pressure (MPa)",
                          {{csv, "relative_density", "axial_pressure_Pa", "measured", 1.0, 1e-6, "series", "measured"},
                           {csv, "relative_density", "axial_pressure_Pa", "fitted", 1.0, 1e-6, "series", "fitted"}},
                          false});
    }
}

}  // namespace

void add_fit(CLI::App& app) {
    CLI::App* fit = app.add_subcommand("fit", "identify granule parameters from measured data");
    fit->require_subcommand(1);
    auto o = std::make_shared<SingleGranuleOptions>();
    CLI::App* single = fit->add_subcommand(
        "single-granule", "E and Py from one granule compressed between two platens (CSV: displacement_m, force_N)");
    single->add_option("--data", o->data, "CSV with columns displacement_m (platen approach), force_N")->required();
    single->add_option("--material", o->material, "material card: start values, Poisson ratio, δe")->required();
    single->add_option("--radius", o->radius, "granule radius, e.g. \"250 um\" (default: half the card's Sauter diameter)");
    single->add_option("--model", o->model, "normal law")->check(CLI::IsMember(normal_model_choices()));
    single->add_option("--json", o->json, "fitted values, 95% confidence intervals and residual (JSON)");
    single->add_option("--out", o->out, "CSV of data and fitted force");
    single->add_option("--plot", o->plot, "PNG of data and fitted force");
    single->callback([o] { run_single_granule(*o); });

    auto b = std::make_shared<BedOptions>();
    CLI::App* bed = fit->add_subcommand(
        "bed", "free parameters from a bed compression profile (CSV: relative_density, axial_pressure_Pa[, phase])");
    bed->add_option("--data", b->data, "CSV with relative_density, axial_pressure_Pa and optional phase (load|unload)")
        ->required();
    bed->add_option("--material", b->material, "material card: start values and fixed parameters")->required();
    bed->add_option("--scenario", b->scenario, "scenario card whose [medium] section sets the medium");
    bed->add_option("--free", b->free, "parameters to fit, comma-separated: Py, kappa_e, E");
    bed->add_option("--integrator", b->integrator, "forward-model solver (default cohortwise; cvode and odeint give the "
                                                   "same curves to 1e-8, many times slower; algebraic: frictionless cards only)")
        ->check(CLI::IsMember({"cohortwise", "cvode", "odeint", "algebraic"}));
    bed->add_option("--points", b->points, "output points per phase of the forward model")->check(CLI::Range(50, 100000));
    bed->add_option("--json", b->json, "fitted values, 95% confidence intervals and residual (JSON)");
    bed->add_option("--out", b->out, "CSV of the measured and fitted curves");
    bed->add_option("--plot", b->plot, "PNG of the measured and fitted curves");
    bed->callback([b] { run_bed(*b); });
}

}  // namespace granpress::cli::commands
