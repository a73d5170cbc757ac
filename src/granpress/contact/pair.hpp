#pragma once
// Pair properties of a contact (DESIGN 1.1): particle–particle, particle–flat punch and
// particle–concave die wall. Walls are rigid (E → ∞, R → ∞ for a punch).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "granpress/core/lanes.hpp"
#include "granpress/material/material.hpp"

namespace granpress::contact {

// One pair, or one pair per lane (`Real` = Lanes, core/lanes.hpp).
template <class Real>
struct BasicPairProperties {
    Real effective_radius = 0.0;         // R*, m
    Real effective_modulus = 0.0;        // E*, Pa
    Real effective_shear_modulus = 0.0;  // G*, Pa
    Real effective_mass = 0.0;           // m*, kg (from the true density)
    Real yield_pressure = 0.0;           // Py of the softer partner, Pa
    Real max_plastic_overlap = std::numeric_limits<double>::infinity();  // δe, m
    Real sliding_friction = 0.0;         // μs (μw for walls)
    Real rolling_friction = 0.0;         // μr, dimensionless
    Real history_gap = 0.0;              // g_hist, m
};
using PairProperties = BasicPairProperties<double>;

inline double sphere_mass(const Material& m, double radius) {
    return m.true_density * (4.0 / 3.0) * std::numbers::pi * radius * radius * radius;
}

namespace detail {
inline double modulus_term(const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus;
}
inline double shear_term(const Material& m) { return (2.0 - m.poisson_ratio) / m.shear_modulus(); }
}  // namespace detail

inline PairProperties particle_pair(const Material& a, double radius_a, const Material& b, double radius_b) {
    PairProperties p;
    p.effective_radius = radius_a * radius_b / (radius_a + radius_b);
    p.effective_modulus = 1.0 / (detail::modulus_term(a) + detail::modulus_term(b));
    p.effective_shear_modulus = 1.0 / (detail::shear_term(a) + detail::shear_term(b));
    const double ma = sphere_mass(a, radius_a), mb = sphere_mass(b, radius_b);
    p.effective_mass = ma * mb / (ma + mb);
    p.yield_pressure = std::min(a.yield_pressure, b.yield_pressure);  // the softer one yields first
    // Both granules are indented about equally, so the smaller limit binds (DESIGN 1.3).
    p.max_plastic_overlap =
        a.delta_e_rule == DeltaERule::per_particle
            ? 2.0 * std::min(a.max_plastic_indentation_ratio * radius_a,
                             b.max_plastic_indentation_ratio * radius_b)
            : std::min(a.max_plastic_indentation_ratio, b.max_plastic_indentation_ratio) * p.effective_radius;
    // Dissimilar surfaces: the mean coefficient (a documented choice, README "Mixtures").
    p.sliding_friction = 0.5 * (a.sliding_friction + b.sliding_friction);
    p.rolling_friction = 0.5 * (a.rolling_friction + b.rolling_friction);
    p.history_gap = 0.5 * (a.history_gap_ratio + b.history_gap_ratio) * p.effective_radius;
    return p;
}

// A granule against a rigid wall, with its material's terms worked out once: the DEM engine makes a
// wall law per contact and step, one contact per lane (`Real` = Lanes) or one alone. A rigid wall
// indents only the particle: its plastic limit is the particle's own (DESIGN 1.3).
class WallPairs {
public:
    explicit WallPairs(const Material& m)
        : effective_modulus_(1.0 / detail::modulus_term(m)),
          effective_shear_modulus_(1.0 / detail::shear_term(m)),
          mass_factor_(m.true_density * (4.0 / 3.0) * std::numbers::pi),
          yield_pressure_(m.yield_pressure),
          indentation_ratio_(m.max_plastic_indentation_ratio),
          per_particle_(m.delta_e_rule == DeltaERule::per_particle),
          wall_friction_(m.wall_friction),
          rolling_friction_(m.rolling_friction),
          history_gap_ratio_(m.history_gap_ratio) {}

    // Flat punch face: R* = R1.
    template <class Real>
    [[gnu::always_inline]] BasicPairProperties<Real> flat(const Real& radius) const {
        return against(radius, radius);
    }
    // Inside a cylinder of radius Rd the surface has relative radii R1·Rd/(Rd−R1) and R1; their
    // geometric mean is R* = R1/√(1 − R1/Rd) (DESIGN 1.1; 1/R1 − 1/Rd would be a spherical cavity).
    template <class Real>
    [[gnu::always_inline]] BasicPairProperties<Real> die(const Real& radius, double die_radius) const {
        using std::sqrt;
        return against(radius, radius / sqrt(1.0 - radius / die_radius));
    }

private:
    template <class Real>
    [[gnu::always_inline]] BasicPairProperties<Real> against(const Real& radius, const Real& effective_radius) const {
        BasicPairProperties<Real> p;
        p.effective_radius = effective_radius;
        p.effective_modulus = effective_modulus_;
        p.effective_shear_modulus = effective_shear_modulus_;
        p.effective_mass = mass_factor_ * radius * radius * radius;  // sphere_mass, left to right as there
        p.yield_pressure = yield_pressure_;
        p.max_plastic_overlap = per_particle_ ? indentation_ratio_ * radius : indentation_ratio_ * effective_radius;
        p.sliding_friction = wall_friction_;
        p.rolling_friction = rolling_friction_;
        p.history_gap = history_gap_ratio_ * effective_radius;
        return p;
    }

    double effective_modulus_, effective_shear_modulus_, mass_factor_, yield_pressure_, indentation_ratio_;
    bool per_particle_;
    double wall_friction_, rolling_friction_, history_gap_ratio_;
};

inline PairProperties particle_flat_wall(const Material& m, double radius) { return WallPairs(m).flat(radius); }

inline PairProperties particle_die_wall(const Material& m, double radius, double die_radius) {
    return WallPairs(m).die(radius, die_radius);
}

}  // namespace granpress::contact
