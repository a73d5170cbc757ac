#include "granpress/io/curve_output.hpp"

#include <algorithm>

#include "granpress/analysis/compaction_summary.hpp"

namespace granpress::io {

CsvTable curve_table(const std::vector<LabelledCurve>& curves) {
    CsvTable t;
    t.header = {"relative_density", "axial_pressure_Pa", "radial_pressure_Pa", "lower_punch_pressure_Pa",
                "coordination_number", "fraction_plastic", "fraction_capped", "phase", "upper_punch_pressure_Pa",
                "stretch", "transmission_ratio", "radial_to_axial_ratio", "fraction_elastic", "fraction_unloading",
                "fraction_separated", "fraction_sliding", "punch_work_J_per_m3", "model", "series"};
    for (const auto& [model, curve] : curves) {
        for (const medium::CurvePoint& p : curve->points) {
            const std::string phase = medium::phase_name(p.phase);
            t.add_row({p.relative_density, p.axial_pressure, p.radial_pressure, p.lower_punch_pressure,
                       p.coordination_number, p.fraction_plastic, p.fraction_capped, phase, p.upper_punch_pressure,
                       p.stretch, p.upper_punch_pressure > 0.0 ? p.lower_punch_pressure / p.upper_punch_pressure : 1.0,
                       p.axial_pressure > 0.0 ? p.radial_pressure / p.axial_pressure : 0.0, p.fraction_elastic,
                       p.fraction_unloading, p.fraction_separated, p.fraction_sliding, p.punch_work, model,
                       model + ":" + phase});
        }
    }
    return t;
}

nlohmann::json curve_summary(const medium::Curve& curve, double initial_density, double contact_yield_pressure) {
    using nlohmann::json;
    std::vector<double> pressure, density;
    double max_density = 0.0;
    for (const medium::CurvePoint& p : curve.points) {
        max_density = std::max(max_density, p.relative_density);
        if (p.phase != medium::Phase::load) continue;
        pressure.push_back(p.upper_punch_pressure);  // what the press measures
        density.push_back(p.relative_density);
    }
    json out;
    out["max_relative_density"] = max_density;
    out["peak_pressure_Pa"] = curve.peak_pressure;
    out["peak_stretch"] = curve.peak_stretch;
    out["elastic_recovery"] = analysis::elastic_recovery(curve.peak_stretch, curve.unload_end_stretch);
    out["unload_end_relative_density"] = initial_density / curve.unload_end_stretch;
    if (const auto h = analysis::heckel_fit(pressure, density)) {
        out["heckel"] = {{"yield_pressure_Pa", h->yield_pressure},
                         {"fit_range_Pa", {h->min_pressure, h->max_pressure}},
                         {"intercept", h->intercept},
                         {"r_squared", h->r_squared},
                         {"points", h->points},
                         {"contact_yield_pressure_Pa", contact_yield_pressure},
                         {"note", "in-die Heckel on upper-punch pressure, loading points with D < 1 between 20 % and "
                                  "80 % of the highest such pressure; not the same quantity as the contact law's Py"}};
    } else {
        out["heckel"] = {{"yield_pressure_Pa", nullptr}, {"fit_range_Pa", nullptr},
                         {"note", "not enough loading points with D < 1"}};
    }
    if (const auto k = analysis::kawakita_fit(pressure, density, initial_density)) {
        out["kawakita"] = {{"a", k->a},
                           {"b", k->b},
                           {"one_over_b_Pa", 1.0 / k->b},
                           {"r_squared", k->r_squared},
                           {"nonlinear", {{"a", k->nonlinear_a}, {"b", k->nonlinear_b}}},
                           {"max_relative_difference", k->max_relative_difference()}};
    } else {
        out["kawakita"] = {{"a", nullptr}, {"b", nullptr}};
    }
    out["solver"] = {{"name", curve.stats.name},
                     {"steps", curve.stats.steps},
                     {"events", curve.stats.events},
                     {"rhs_evaluations", curve.stats.rhs_evaluations},
                     {"breakpoints", curve.stats.breakpoints},
                     {"reinitialisations", curve.stats.reinitialisations}};
    out["warnings"] = curve.warnings;
    return out;
}

}  // namespace granpress::io
