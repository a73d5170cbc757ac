#pragma once
// Material cards (models/materials/*.toml) → validated Material.
#include <map>
#include <string>

#include "granpress/io/card.hpp"
#include "granpress/material/material.hpp"

namespace granpress::io {

struct MaterialCard {
    Material material;
    std::map<std::string, std::string> provenance;  // key → source or "assumed"
    std::string path;
};

// Reads and validates a card; InputError (exit 2) with file, line, key and range otherwise.
MaterialCard load_material_card(const std::string& path);
MaterialCard read_material_card(const CardTable& card);

// δe ≥ δy for every contact type the material can form: particle–particle over its size range,
// particle–punch and (when die_diameter > 0) particle–die wall. Throws InputError naming the case;
// `key` is the card key that set κe (max_plastic_indentation_ratio or intragranular_porosity).
void check_cap_against_yield(const Material& m, const std::string& where, double die_diameter = 0.0,
                             const std::string& key = "max_plastic_indentation_ratio");

}  // namespace granpress::io
