#include "granpress/io/dem_run_inputs.hpp"

#include <fmt/format.h>

#include "granpress/contact/contact_law.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/dem_card.hpp"
#include "granpress/io/material_card.hpp"
#include "granpress/io/packing.hpp"
#include "granpress/io/scenario_card.hpp"

namespace granpress::io {

DemRunInputs read_dem_run_inputs(const std::string& material_path, const std::string& scenario_path,
                                 const std::string& packing_path) {
    DemRunInputs in;
    in.material_path = material_path;
    in.material_text = read_card_text(material_path);
    in.scenario_path = scenario_path;
    in.scenario_text = read_card_text(scenario_path);
    in.packing_path = packing_path;
    if (!packing_path.empty()) in.packing = read_packing_csv(packing_path);
    return in;
}

DemRun prepare_dem_run(const DemRunInputs& d) {
    const MaterialCard card = read_material_card(parse_card(d.material_text, d.material_path));
    const ScenarioCard scenario = read_scenario_card(parse_card(d.scenario_text, d.scenario_path));
    DemRun run;
    run.scenario_name = scenario.name;
    dem::DieRunInput& in = run.input;
    in.material = card.material;
    in.die = scenario.die;
    in.fill = scenario.fill;
    in.protocol = scenario.protocol;
    in.settings = read_dem_section(scenario.dem);
    if (d.seed) in.settings.seed = static_cast<std::uint64_t>(*d.seed);
    if (d.density_scaling) in.settings.density_scaling = *d.density_scaling;
    if (d.time_step_factor) in.settings.time_step_factor = *d.time_step_factor;
    if (!d.model.empty()) {
        const auto model = contact::normal_model_from_name(d.model);
        if (!model) throw InputError(fmt::format("option --model: unknown law \"{}\" (allowed: hertz, thornton-ning, "
                                         "thornton-ning-capped)", d.model));
        in.settings.normal_model = *model;
    }
    in.packing = d.packing;
    if (!in.fill.particle_count && !in.fill.fill_height && !in.packing)
        throw InputError(fmt::format("{}: [die] needs particle_count or fill_height for a DEM run", d.scenario_path));
    check_cap_against_yield(in.material, d.material_path, in.die.diameter);
    return run;
}

}  // namespace granpress::io
