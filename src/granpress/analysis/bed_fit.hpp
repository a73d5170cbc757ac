#pragma once
// Granule parameters from a measured bed compression profile, with the effective medium as the
// forward model (issue 6): the free parameters are fitted so that the medium's density at each
// measured pressure matches the measured density, on loading and (if given) unloading.
#include <string>
#include <vector>

#include "granpress/analysis/least_squares.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/settings.hpp"

namespace granpress::analysis {

struct BedProfile {
    std::vector<double> relative_density;
    std::vector<double> axial_pressure;  // Pa, upper punch
    std::vector<bool> unloading;         // per point: on the unloading branch
};

// Card names of the parameters that can be freed: "yield_pressure", "max_plastic_indentation_ratio",
// "young_modulus" (flags: Py, kappa_e, E).
struct BedFitSetup {
    Material start;
    medium::MediumSettings settings;
    medium::CurveRequest request;  // die column and points; the target is the profile's peak pressure
    medium::IntegratorKind integrator = medium::IntegratorKind::cvode;
    std::vector<std::string> free;
};

// Checks the profile (InputError: too few points, density outside (0, 1.5), pressure not positive
// or apparently in MPa, loading branch not increasing) before fitting.
void check_bed_profile(const BedProfile& profile, std::size_t free_parameters);

LeastSquaresResult fit_bed(const BedFitSetup& setup, const BedProfile& profile);

// The medium's curve for a material: the forward model, also for plotting the fitted curve.
medium::Curve bed_curve(const Material& m, const BedFitSetup& setup, double peak_pressure, bool unload);

// Sets a card-named parameter on a material.
void set_parameter(Material& m, const std::string& name, double value);

}  // namespace granpress::analysis
