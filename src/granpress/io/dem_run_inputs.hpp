#pragma once
// The inputs of a `granpress dem` run, whole: the cards' text rather than their paths, the
// packing's spheres and the flags. A checkpoint holds them, so that `--resume DIR` needs nothing
// else and does not depend on files that may have changed or gone since the run started.
#include <optional>
#include <string>
#include <vector>

#include "granpress/dem/die_compaction.hpp"

namespace granpress::io {

struct DemRunInputs {
    std::string material_path, material_text;  // the path for messages and the summary
    std::string scenario_path, scenario_text;
    std::string packing_path;                            // "" when the run fills the die
    std::optional<std::vector<dem::SphereSpec>> packing;  // read from packing_path
    // Flags that override the scenario's [dem] section.
    std::optional<long> seed;
    std::optional<double> density_scaling, time_step_factor;
    std::string model;  // normal law; "" keeps the card's
    // How the run is carried out, not what it computes (the result is the same for any thread
    // count): recorded so that a resumed run goes on as it was started.
    int threads = 1;
    double checkpoint_every = 0.0;  // s of wall-clock time; 0: no checkpoints
};

// Reads the cards and the packing named; InputError naming the file otherwise.
DemRunInputs read_dem_run_inputs(const std::string& material_path, const std::string& scenario_path,
                                 const std::string& packing_path);

struct DemRun {
    dem::DieRunInput input;
    std::string scenario_name;
};

// Parses and validates the inputs (InputError naming file, line and key): the same run whether
// the inputs come from the files or from a checkpoint.
DemRun prepare_dem_run(const DemRunInputs& inputs);

}  // namespace granpress::io
