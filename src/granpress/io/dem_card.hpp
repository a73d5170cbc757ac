#pragma once
// The [dem] section of a scenario card (DESIGN 3.1) → dem::RunSettings, every key checked with
// file, line and range; unknown keys are errors (finish()).
#include <optional>

#include "granpress/dem/run_settings.hpp"
#include "granpress/io/card.hpp"

namespace granpress::io {

// Defaults of RunSettings for a missing section or key.
dem::RunSettings read_dem_section(const std::optional<CardTable>& section);

}  // namespace granpress::io
