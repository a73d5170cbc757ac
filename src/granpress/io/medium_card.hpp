#pragma once
// The [medium] section of a scenario card (DESIGN 3.1) → MediumSettings. Keys absent from the
// card keep the values already in `settings` (the defaults); unknown keys are an InputError with
// file, line and key (finish() is called here).
#include "granpress/io/card.hpp"
#include "granpress/medium/settings.hpp"

namespace granpress::io {

// Keys: initial_density, closure ("linear" | "neighbour-shell"), initial_coordination (Z0),
// coordination_slope (k), neighbour_shell_amplitude (A), neighbour_shell_exponent (α),
// neighbour_shell_max_gap (largest r/2R − 1 represented), neighbour_shell_table (CSV with columns
// distance_ratio = r/2R and neighbour_count = N(r), relative to the card), orientation_nodes,
// gap_nodes, size_classes, birth_density_limit.
void read_medium_card(const CardTable& medium, medium::MediumSettings& settings);

// A closure file: a card holding only a [medium] table (e.g. closure.toml or closure-linear.toml
// of `granpress compare --calibrate`), read over `settings`.
void read_closure_file(const std::string& path, medium::MediumSettings& settings);

// The (r/2R, N) table of a neighbour-shell closure from a CSV file.
void read_neighbour_table(const std::string& path, medium::ClosureSettings& closure);

}  // namespace granpress::io
