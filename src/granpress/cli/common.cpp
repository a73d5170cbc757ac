#include "granpress/cli/common.hpp"

#include <fmt/format.h>

#include "granpress/contact/contact_law.hpp"
#include "granpress/core/error.hpp"

namespace granpress::cli {

double quantity_flag(const std::string& flag, const std::string& text, const Dimension& dimension) {
    try {
        return parse_quantity_as(text, dimension);
    } catch (const InputError& e) {
        throw InputError(fmt::format("option {}: {}", flag, e.what()));
    }
}

std::vector<std::string> normal_model_choices() {
    std::vector<std::string> out;
    for (auto& [name, model] : contact::normal_model_names) out.emplace_back(name);
    return out;
}

NormalModel normal_model_flag(const std::string& text) {
    if (auto m = contact::normal_model_from_name(text)) return *m;
    throw InputError(fmt::format("option --model: unknown law \"{}\" (allowed: hertz, thornton-ning, "
                                 "thornton-ning-capped)", text));
}

medium::IntegratorKind integrator_flag(const std::string& text) {
    if (auto k = medium::integrator_from_name(text)) return *k;
    throw InputError(fmt::format("option --integrator: unknown solver \"{}\" (allowed: cohortwise, cvode, odeint, "
                                 "algebraic)", text));
}

std::string integrator_help(const std::string& what) {
    return what + ": cohortwise (default: every cohort's stick/slip solution in closed form with its own events, exact "
                  "to rounding, the fastest), cvode or odeint (the whole-bed ODE through SUNDIALS CVODE or Boost.Odeint, "
                  "rtol 1e-8, the independent references), or algebraic (frictionless cards only: closed form)";
}

double representative_radius(const Material& m) { return 0.5 * m.size.sauter_diameter(); }

}  // namespace granpress::cli
