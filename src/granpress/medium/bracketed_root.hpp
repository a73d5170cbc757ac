#pragma once
// Roots of continuous functions on a bracket, for the medium's solvers.
#include <cmath>
#include <cstdint>
#include <utility>

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::medium {

// Which end of a root's final bracket a guess takes: on the side of a or of b (the root then lies
// between it and the other end, never past it).
enum class BracketEnd { side_of_a, side_of_b };

// The final bracket of a root of a continuous function on [a, b] with f(a)·f(b) ≤ 0, to `bits` bits
// (52: ~2e-15 relative; fewer for a root that only places an output grid), ordered as given (first on
// the side of a), and its middle, bracketed_root: Alefeld, Potra and Shi's TOMS 748
// (Boost.Math), which never leaves the bracket. Used by the algebraic oracle and for the phase-end
// guesses that set every solver's output grid. It takes 8 and 23 evaluations of the bed for the default
// curve's peak and unloading end, where the Illinois variant of regula falsi took 13 and 35: the bed near
// the unloading threshold is a sum of (λk − λ)^{3/2} terms that end one by one, on which regula falsi creeps.
template <class F>
std::pair<double, double> root_bracket(F&& f, double a, double b, double fa, double fb, int bits) {
    if (fa == 0.0) return {a, a};
    if (fb == 0.0) return {b, b};
    if (!((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)))
        throw NumericalError(fmt::format("no root bracketed on [{:.15g}, {:.15g}] (f = {:g}, {:g})", a, b, fa, fb));
    std::uintmax_t iterations = 200;
    const auto bracket =
        a < b ? boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(bits), iterations)
              : boost::math::tools::toms748_solve(f, b, a, fb, fa, boost::math::tools::eps_tolerance<double>(bits), iterations);
    return a < b ? bracket : std::pair{bracket.second, bracket.first};
}

template <class F>
double bracketed_root(F&& f, double a, double b, double fa, double fb) {
    const auto [at_a, at_b] = root_bracket(f, a, b, fa, fb, 52);
    return 0.5 * (at_a + at_b);
}

// The `bits`-bit guess, the end of root_bracket's bracket at `end`, and the 52-bit root, which refines
// that bracket instead of starting again: {guess, root}.
template <class F>
std::pair<double, double> guess_and_root(F&& f, double a, double b, double fa, double fb, int bits, BracketEnd end) {
    const auto [at_a, at_b] = root_bracket(f, a, b, fa, fb, bits);
    const double guess = end == BracketEnd::side_of_a ? at_a : at_b;
    if (at_a == at_b) return {guess, guess};
    return {guess, bracketed_root(f, at_a, at_b, f(at_a), f(at_b))};
}

}  // namespace granpress::medium
