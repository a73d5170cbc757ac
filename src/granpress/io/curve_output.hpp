#pragma once
// Tables and summaries of `granpress curve` (DESIGN 3, 3.1): the CSV columns and JSON keys that
// scripts rely on.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granpress/io/csv.hpp"
#include "granpress/medium/curve.hpp"

namespace granpress::io {

// One labelled curve (the model name: several when `--model both`).
struct LabelledCurve {
    std::string model;
    const medium::Curve* curve = nullptr;
};

// Columns: relative_density, axial_pressure_Pa, radial_pressure_Pa, lower_punch_pressure_Pa,
// coordination_number, fraction_plastic, fraction_capped, phase, then upper_punch_pressure_Pa,
// stretch, transmission_ratio, radial_to_axial_ratio, fraction_elastic, fraction_unloading,
// fraction_separated, fraction_sliding, punch_work_J_per_m3, model, series (model:phase).
CsvTable curve_table(const std::vector<LabelledCurve>& curves);

// The summary keys of DESIGN 3.1 for one curve (inputs are added by the caller).
nlohmann::json curve_summary(const medium::Curve& curve, double initial_density, double contact_yield_pressure);

}  // namespace granpress::io
