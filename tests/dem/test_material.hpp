#pragma once
// The project's default card, read once for the DEM tests (working directory = repo root).
#include "granpress/io/material_card.hpp"

namespace granpress::test {
inline const Material& mcc() {
    static const Material m = io::load_material_card("models/materials/mcc-granules.toml").material;
    return m;
}
}  // namespace granpress::test
