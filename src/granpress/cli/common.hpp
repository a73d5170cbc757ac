#pragma once
// Helpers shared by the subcommands: flags with units, cards, plots.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "granpress/core/quantity.hpp"
#include "granpress/io/material_card.hpp"
#include "granpress/medium/curve.hpp"

namespace granpress::cli {

// A flag value with units ("350 um"); InputError naming the flag otherwise.
double quantity_flag(const std::string& flag, const std::string& text, const Dimension& dimension);

// The model flag's allowed values, from the one registry of laws.
std::vector<std::string> normal_model_choices();
NormalModel normal_model_flag(const std::string& text);

// The medium solver named by an --integrator flag (its allowed values are checked by CLI11).
medium::IntegratorKind integrator_flag(const std::string& text);
// One help text for every --integrator flag; `what` says where the choice applies.
std::string integrator_help(const std::string& what);

// The representative radius of a card's size distribution for single-pair commands: half the
// Sauter diameter (the monodisperse bed with the same surface per volume).
double representative_radius(const Material& m);

}  // namespace granpress::cli

namespace granpress::cli::commands {

// A DEM die run into a directory (`granpress dem`); `granpress compare` runs it too.
struct DemOptions {
    std::string material, scenario, out_dir, packing, model;
    int threads = 0;
    std::optional<long> seed;
    std::optional<double> density_scaling, time_step_factor;
    std::string checkpoint_every;  // a time ("30 s", "10 min"); "": no checkpoints
    std::string resume;            // a run directory with a checkpoint: go on from there
};
void run_dem(const DemOptions& options);

void add_contact(CLI::App& app);
void add_curve(CLI::App& app);
void add_fit(CLI::App& app);
void add_screen(CLI::App& app);
void add_compare(CLI::App& app);
void add_collide(CLI::App& app);
void add_dem(CLI::App& app);
}  // namespace granpress::cli::commands
