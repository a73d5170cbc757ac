#pragma once
// Scenario cards (models/scenarios/*.toml): the die, its fill and the press protocol (DESIGN 3.1).
// The [dem] and [medium] sections are handed, unread, to the subcommand that owns them; that
// subcommand reads its keys and calls finish() on the section, so unknown keys are still caught.
#include <optional>
#include <string>

#include "granpress/io/card.hpp"
#include "granpress/material/process.hpp"

namespace granpress::io {

struct ScenarioCard {
    std::string path;
    std::string name;
    Die die;
    Fill fill;
    Protocol protocol;
    std::optional<CardTable> dem;     // [dem]
    std::optional<CardTable> medium;  // [medium]
};

ScenarioCard load_scenario_card(const std::string& path);
ScenarioCard read_scenario_card(const CardTable& card);

}  // namespace granpress::io
