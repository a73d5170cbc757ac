#pragma once
// One row of a formulation screen: the effective-medium curve of a formulation and the numbers
// users quote from it (DESIGN 1.8), or the reason it could not be computed.
#include <optional>
#include <string>
#include <vector>

#include "granpress/material/formulation.hpp"
#include "granpress/material/process.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/settings.hpp"

namespace granpress::analysis {

struct ScreenSetup {
    medium::MediumSettings settings;
    medium::CurveRequest request;  // protocol; its die column is set per formulation
    medium::IntegratorKind integrator = medium::IntegratorKind::cohortwise;
    Die die;    // diameter 0: no die-wall friction
    Fill fill;  // sets the bed height for the Janssen column
    std::vector<double> target_pressures, target_densities;
};

struct ScreenOutcome {
    std::string status = "ok";  // or the reason the row failed
    std::vector<std::optional<double>> density_at_pressure;  // per target pressure (nullopt: not reached)
    std::vector<std::optional<double>> pressure_at_density;  // per target density, Pa
    std::optional<double> heckel_yield_pressure;             // Pa
    std::optional<double> kawakita_a, kawakita_b;            // b in 1/Pa
    std::optional<double> elastic_recovery;
    double max_density = 0.0;
    double peak_pressure = 0.0;           // upper punch, Pa
    double radial_to_axial_ratio = 0.0;   // σrr/σzz at peak load
    double lower_to_upper_ratio = 0.0;    // punch pressure transmission at peak load
    double solve_seconds = 0.0;
};

// Never throws for a bad formulation or a solver failure: they become the status.
ScreenOutcome screen_formulation(const Formulation& formulation, const ScreenSetup& setup);

}  // namespace granpress::analysis
