#pragma once
// Gauss quadrature for a positive weight function on [a, b]: the rule that integrates
// ∫ w(x) p(x) dx exactly for every polynomial p of degree < 2·count. Used where a distribution
// (granule sizes by surface) is to be represented by a few classes with the best accuracy a few
// nodes can give, the quadrature-based moment idea of population balances.
#include <functional>
#include <vector>

namespace granpress {

struct QuadratureRule {
    std::vector<double> nodes;    // in (a, b), increasing (Gauss–Radau: the last is b)
    std::vector<double> weights;  // positive, summing to ∫ w over [a, b]
};

// Golub–Welsch on the Jacobi matrix of w's orthogonal polynomials, whose recurrence comes from the
// discretised Stieltjes procedure on a composite Gauss–Legendre grid (512 points): exact to rounding
// for weights smooth on [a, b]. count in [1, 64]; w must be finite and non-negative with ∫ w > 0.
QuadratureRule weighted_gauss(const std::function<double(double)>& weight, double a, double b, int count);

// Gauss–Radau for the same weight: `count` nodes, the last one at b, exact for w·p with p of degree
// < 2·count − 1. For integrals whose features of interest sit at b itself.
QuadratureRule weighted_gauss_radau(const std::function<double(double)>& weight, double a, double b, int count);

// ∫ f over [a, b] on the same composite Gauss–Legendre grid: exact to rounding for f smooth on [a, b].
double integrate_smooth(const std::function<double(double)>& f, double a, double b);

}  // namespace granpress
