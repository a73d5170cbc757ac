#pragma once
// Pair properties of two spheres of one material (DESIGN 1.1) at the cost of a few products:
// the DEM engine makes a law per contact and step.
#include <algorithm>
#include <numbers>

#include "granpress/contact/pair.hpp"
#include "granpress/core/lanes.hpp"
#include "granpress/material/material.hpp"

namespace granpress::contact {

// particle_pair(m, R1, m, R2) for one material, with the material's terms worked out once: the
// same doubles, operation for operation (tests/contact/pair_test.cpp compares them bit for bit),
// for the DEM engine that makes a law per contact and step.
class SameMaterialPairs {
public:
    explicit SameMaterialPairs(const Material& m)
        : yield_pressure_(m.yield_pressure),
          indentation_ratio_(m.max_plastic_indentation_ratio),
          per_particle_(m.delta_e_rule == DeltaERule::per_particle),
          effective_modulus_(1.0 / (detail::modulus_term(m) + detail::modulus_term(m))),
          effective_shear_modulus_(1.0 / (detail::shear_term(m) + detail::shear_term(m))),
          mass_factor_(m.true_density * (4.0 / 3.0) * std::numbers::pi),
          sliding_friction_(0.5 * (m.sliding_friction + m.sliding_friction)),
          rolling_friction_(0.5 * (m.rolling_friction + m.rolling_friction)),
          history_gap_factor_(0.5 * (m.history_gap_ratio + m.history_gap_ratio)) {}

    // `Real` = Lanes: one pair per lane, each with the doubles of the scalar call.
    template <class Real>
    [[gnu::always_inline]] BasicPairProperties<Real> operator()(const Real& radius_a, const Real& radius_b) const {
        BasicPairProperties<Real> p;
        p.effective_radius = radius_a * radius_b / (radius_a + radius_b);
        p.effective_modulus = effective_modulus_;
        p.effective_shear_modulus = effective_shear_modulus_;
        // sphere_mass: ((ρ · 4/3) · π) · R · R · R, evaluated left to right as there.
        const Real ma = mass_factor_ * radius_a * radius_a * radius_a;
        const Real mb = mass_factor_ * radius_b * radius_b * radius_b;
        p.effective_mass = ma * mb / (ma + mb);
        p.yield_pressure = yield_pressure_;
        const double ratio = indentation_ratio_;
        p.max_plastic_overlap = per_particle_ ? 2.0 * min_of<Real>(ratio * radius_a, ratio * radius_b)
                                              : ratio * p.effective_radius;
        p.sliding_friction = sliding_friction_;
        p.rolling_friction = rolling_friction_;
        p.history_gap = history_gap_factor_ * p.effective_radius;
        return p;
    }

private:
    double yield_pressure_, indentation_ratio_;
    bool per_particle_;
    double effective_modulus_, effective_shear_modulus_, mass_factor_;
    double sliding_friction_, rolling_friction_, history_gap_factor_;
};

}  // namespace granpress::contact
