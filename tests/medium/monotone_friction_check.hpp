#pragma once
// The exact result of DESIGN 1.5 for friction under monotone loading, shared by every solver's test:
// each cohort's tangential force at the peak equals a 1-D quadrature in λ (friction_quadrature).
#include <algorithm>
#include <cmath>

#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/friction_quadrature.hpp"
#include "medium_test_material.hpp"

namespace granpress::medium::testing {

// Monodisperse, births (k = 12), few nodes: loaded to D = 0.95, so that the phase ends at its
// limit, not at a stop event.
inline MediumModel monotone_friction_model(double mu) {
    MediumSettings s = test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.orientation_nodes = 16;
    s.gap_nodes = 4;
    return build_medium_model(test_material(mu), s);
}
inline CurveRequest monotone_loading_request() {
    CurveRequest request;
    request.target_density = 0.95;
    request.unload = false;
    request.points = 10;
    return request;
}

struct QuadratureAgreement {
    double worst = 0.0;    // largest |T − T_quadrature|, N
    double largest = 0.0;  // largest Coulomb limit μFn, N: the scale of `worst`
    int sliding = 0, sticking = 0;  // cohorts at the limit and inside it
};

inline QuadratureAgreement against_monotone_quadrature(const MediumModel& model, const Curve& c, double mu) {
    QuadratureAgreement out;
    const PairType& pair = model.pairs[0];
    for (std::size_t k = 0; k < model.cohorts.size(); ++k) {
        const double exact = monotone_loading_tangential_force(pair, model.cohorts[k], c.peak_stretch);
        const double limit = mu * evaluate_cohort(pair, model.cohorts[k], {}, c.peak_stretch).normal.force;
        out.worst = std::max(out.worst, std::abs(c.peak_tangential_force[k] - exact));
        out.largest = std::max(out.largest, limit);
        if (limit > 0.0) (std::abs(exact - limit) < 1e-9 * limit ? out.sliding : out.sticking) += 1;
    }
    return out;
}

}  // namespace granpress::medium::testing
