// granpress fit: granule parameters from measured data (issue 6).
//   fit single-granule: E and Py from one granule compressed between two platens.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granpress/analysis/single_granule_fit.hpp"
#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"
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
}

}  // namespace granpress::cli::commands
