#include "granpress/analysis/single_granule_fit.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "granpress/contact/contact_law.hpp"
#include "granpress/core/error.hpp"

namespace granpress::analysis {

std::vector<double> platen_force(const Material& m, double radius, NormalModel model,
                                 const std::vector<double>& displacement) {
    // Two identical granule–platen contacts in series carry the same force, so each takes half
    // the approach.
    const auto law = contact::make_normal_law(contact::particle_flat_wall(m, radius), model);
    contact::NormalHistory history;
    std::vector<double> force;
    force.reserve(displacement.size());
    for (double u : displacement) {
        const auto s = contact::evaluate_normal(law, 0.5 * u, history);
        history = s.history;
        force.push_back(s.force);
    }
    return force;
}

LeastSquaresResult fit_single_granule(const Material& start, double radius, NormalModel model, const PlatenTest& test) {
    const std::size_t n = test.displacement.size();
    if (n != test.force.size()) throw InputError("single-granule data: displacement and force columns differ in length");
    if (n < 5) throw InputError(fmt::format("single-granule data: {} points; at least 5 are needed to fit E and Py", n));
    double peak_displacement = 0.0, peak_force = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(test.displacement[i]) || !std::isfinite(test.force[i]))
            throw InputError(fmt::format("single-granule data row {}: not a finite number", i + 1));
        if (test.displacement[i] < 0.0 || test.force[i] < 0.0)
            throw InputError(fmt::format("single-granule data row {}: displacement and force must be >= 0", i + 1));
        peak_displacement = std::max(peak_displacement, test.displacement[i]);
        peak_force = std::max(peak_force, test.force[i]);
    }
    if (peak_displacement >= 2.0 * radius)
        throw InputError(fmt::format("single-granule data: displacement {:g} m is beyond the granule diameter {:g} m "
                                     "(are the values in um rather than m? columns are SI: displacement_m, force_N)",
                                     peak_displacement, 2.0 * radius));
    if (!(peak_force > 0.0)) throw InputError("single-granule data: all forces are zero");
    // Loading must be monotone up to the peak (unloading may follow).
    const std::size_t peak = static_cast<std::size_t>(
        std::max_element(test.displacement.begin(), test.displacement.end()) - test.displacement.begin());
    for (std::size_t i = 1; i <= peak; ++i)
        if (test.displacement[i] < test.displacement[i - 1])
            throw InputError(fmt::format("single-granule data row {}: displacement decreases before the peak "
                                         "(loading must be monotone; give one load-unload cycle)", i + 1));
    for (std::size_t i = peak + 1; i < n; ++i)
        if (test.displacement[i] > test.displacement[i - 1])
            throw InputError(fmt::format("single-granule data row {}: displacement increases again after unloading began", i + 1));

    auto residual = [&](const std::vector<double>& p, std::vector<double>& out) {
        Material m = start;
        m.young_modulus = p[0];
        m.yield_pressure = std::min(p[1], 0.5 * p[0]);  // keep the law defined while searching
        const auto model_force = platen_force(m, radius, model, test.displacement);
        for (std::size_t i = 0; i < n; ++i) out[i] = (model_force[i] - test.force[i]) / peak_force;
    };
    return fit_positive_parameters({"young_modulus", "yield_pressure"}, {start.young_modulus, start.yield_pressure}, n,
                                   residual);
}

}  // namespace granpress::analysis
