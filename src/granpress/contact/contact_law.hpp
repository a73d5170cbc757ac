#pragma once
// The one place that turns a model name into a law, and the bundle both solvers use.
#include <array>
#include <optional>
#include <string_view>

#include "granpress/contact/normal.hpp"
#include "granpress/contact/pair.hpp"
#include "granpress/contact/rolling.hpp"
#include "granpress/contact/tangential.hpp"

namespace granpress::contact {

inline constexpr std::array<std::pair<std::string_view, NormalModel>, 3> normal_model_names{{
    {"hertz", NormalModel::hertz},
    {"thornton-ning", NormalModel::thornton_ning},
    {"thornton-ning-capped", NormalModel::thornton_ning_capped},
}};

inline std::optional<NormalModel> normal_model_from_name(std::string_view name) {
    for (auto& [n, m] : normal_model_names)
        if (n == name) return m;
    return std::nullopt;
}

inline constexpr std::string_view model_name(NormalModel model) {
    for (auto& [n, m] : normal_model_names)
        if (m == model) return n;
    return "?";
}

// One contact's laws, or one contact's per lane (`Real` = Lanes, core/lanes.hpp).
template <class Real>
struct BasicContactLaw {
    BasicNormalLaw<Real> normal;
    BasicTangentialLaw<Real> tangential;
    BasicRollingLaw<Real> rolling;
    Real history_gap = 0.0;
};
using ContactLaw = BasicContactLaw<double>;

template <class Real>
[[gnu::always_inline]] inline BasicContactLaw<Real> make_contact_law(const BasicPairProperties<Real>& pair,
                                                                     NormalModel model, RollingModel rolling) {
    return {make_normal_law(pair, model), make_tangential_law(pair), make_rolling_law(pair, rolling), pair.history_gap};
}

}  // namespace granpress::contact
