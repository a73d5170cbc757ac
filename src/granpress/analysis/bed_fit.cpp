#include "granpress/analysis/bed_fit.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "granpress/analysis/compaction_summary.hpp"
#include "granpress/core/error.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::analysis {

void set_parameter(Material& m, const std::string& name, double value) {
    if (name == "yield_pressure") m.yield_pressure = value;
    else if (name == "young_modulus") m.young_modulus = value;
    else if (name == "max_plastic_indentation_ratio") m.max_plastic_indentation_ratio = value;
    else throw InputError(fmt::format("cannot fit '{}' (free parameters: Py, kappa_e, E)", name));
}

void check_bed_profile(const BedProfile& p, std::size_t free_parameters) {
    const std::size_t n = p.relative_density.size();
    if (n < free_parameters + 3)
        throw InputError(fmt::format("bed profile: {} points; at least {} are needed to fit {} parameter(s)", n,
                                     free_parameters + 3, free_parameters));
    double peak = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(p.relative_density[i] > 0.0 && p.relative_density[i] < 1.5))
            throw InputError(fmt::format("bed profile row {}: relative density {:g} outside (0, 1.5)", i + 1,
                                         p.relative_density[i]));
        if (!(p.axial_pressure[i] > 0.0))
            throw InputError(fmt::format("bed profile row {}: axial pressure must be positive (Pa)", i + 1));
        peak = std::max(peak, p.axial_pressure[i]);
    }
    if (peak < 1e4)
        throw InputError(fmt::format("bed profile: the highest pressure is {:g} Pa; the column is axial_pressure_Pa "
                                     "(are the values in MPa?)", peak));
    for (std::size_t i = 1; i < n; ++i) {
        if (p.unloading[i] || p.unloading[i - 1]) continue;
        if (!(p.relative_density[i] > p.relative_density[i - 1]) || !(p.axial_pressure[i] > p.axial_pressure[i - 1]))
            throw InputError(fmt::format("bed profile row {}: density and pressure must both increase along loading "
                                         "(non-monotone loading branch)", i + 1));
    }
}

medium::Curve bed_curve(const Material& m, const BedFitSetup& setup, double peak_pressure, bool unload) {
    medium::CurveRequest request = setup.request;
    request.target_pressure = peak_pressure;
    request.unload = unload;
    request.reload = false;
    request.target_density.reset();
    return medium::run_curve(medium::build_medium_model(m, setup.settings), request, setup.integrator);
}

LeastSquaresResult fit_bed(const BedFitSetup& setup, const BedProfile& profile) {
    check_bed_profile(profile, setup.free.size());
    const double peak = *std::max_element(profile.axial_pressure.begin(), profile.axial_pressure.end());
    const bool with_unloading = std::find(profile.unloading.begin(), profile.unloading.end(), true) != profile.unloading.end();
    std::vector<double> start;
    for (const auto& name : setup.free) {
        Material probe = setup.start;
        set_parameter(probe, name, 1.0);  // validates the name
        start.push_back(name == "yield_pressure" ? setup.start.yield_pressure
                        : name == "young_modulus" ? setup.start.young_modulus
                                                  : setup.start.max_plastic_indentation_ratio);
    }
    auto residual = [&](const std::vector<double>& values, std::vector<double>& out) {
        Material m = setup.start;
        for (std::size_t k = 0; k < values.size(); ++k) set_parameter(m, setup.free[k], values[k]);
        m.max_plastic_indentation_ratio = std::min(m.max_plastic_indentation_ratio, 1.0);
        const medium::Curve curve = bed_curve(m, setup, peak, with_unloading);
        std::vector<double> load_p, load_d, unload_p, unload_d;
        for (const auto& point : curve.points) {
            const bool loading = point.phase == medium::Phase::load;
            (loading ? load_p : unload_p).push_back(point.upper_punch_pressure);
            (loading ? load_d : unload_d).push_back(point.relative_density);
        }
        // Unloading starts at the peak of loading and runs towards lower pressure: prepend the
        // peak, then reverse so the interpolation sees increasing pressure.
        if (!load_p.empty()) {
            unload_p.insert(unload_p.begin(), load_p.back());
            unload_d.insert(unload_d.begin(), load_d.back());
        }
        std::reverse(unload_p.begin(), unload_p.end());
        std::reverse(unload_d.begin(), unload_d.end());
        for (std::size_t i = 0; i < profile.relative_density.size(); ++i) {
            const bool unload = profile.unloading[i];
            const auto& p = unload ? unload_p : load_p;
            const auto& d = unload ? unload_d : load_d;
            const double at = profile.axial_pressure[i];
            // A pressure outside the branch (the measured peak is the model's, up to round-off)
            // compares with the nearer end of the branch.
            const double density = at <= p.front() ? d.front() : at >= p.back() ? d.back() : *interpolate_monotone(p, d, at);
            out[i] = density - profile.relative_density[i];
        }
    };
    return fit_positive_parameters(setup.free, start, profile.relative_density.size(), residual);
}

}  // namespace granpress::analysis
