#pragma once
// The second oracle (DESIGN 1.6): with friction and monotone loading, a cohort's tangential force
// is a 1-D quadrature in λ. Stick: T(λ) = T(λs) + ∫_λ^{λs} kt (du/dλ') dλ' (seed eq. 6, incremental);
// slide: T = μ Fn; slip onset where the quadrature reaches μ Fn, re-stick where the stick rate
// falls inside the cone. Independent of the ODE machinery: GSL adaptive quadrature and bisection.
#include "granpress/medium/medium_model.hpp"

namespace granpress::medium {

// T of `cohort` after loading from first touch down to `stretch` (0 if it never touched).
double monotone_loading_tangential_force(const PairType& pair, const Cohort& cohort, double stretch);

}  // namespace granpress::medium
