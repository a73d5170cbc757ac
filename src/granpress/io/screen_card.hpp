#pragma once
// Screening grid cards (models/screens/*.toml): a base material (or a mixture of cards by mass
// fraction), the card keys to vary, the die and protocol, and the targets to report.
// Every row is validated through the material-card reader itself; a row that fails carries its
// reason (the table goes on), a grid card that is wrong is rejected whole before anything runs.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "granpress/io/card.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/material/formulation.hpp"

namespace granpress::io {

struct ScreenRow {
    std::vector<std::string> inputs;        // one text per ScreenCard::input_columns entry
    std::optional<Formulation> formulation;  // absent: the row is invalid, see `error`
    std::string error;
};

struct ScreenCard {
    std::string path, name;
    std::vector<std::string> input_columns;
    std::vector<ScreenRow> rows;
    std::vector<double> target_pressures;  // Pa: report the density reached at each
    std::vector<double> target_densities;  // report the pressure needed for each
    ScenarioCard scenario;                 // die, protocol and [medium] (from `scenario` or inline)
};

// Largest grid accepted: larger ones are refused before any row is built, with the estimate.
inline constexpr std::size_t max_screen_rows = 2'000'000;

ScreenCard load_screen_card(const std::string& path);

}  // namespace granpress::io
