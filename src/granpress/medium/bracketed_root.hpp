#pragma once
// Roots of continuous functions on a bracket, for the medium's solvers.
#include <cmath>
#include <cstdint>
#include <utility>

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::medium {

// Root of a continuous function on a bracket [a, b] with f(a)·f(b) ≤ 0, to `bits` bits (52: ~2e-15
// relative; fewer for a root that only places an output grid): Alefeld,
// Potra and Shi's TOMS 748 (Boost.Math), which never leaves the bracket. Used by the algebraic oracle
// and for the phase-end guesses that set every solver's output grid. It takes 8 and 23 evaluations of
// the bed for the default curve's peak and unloading end, where the Illinois variant of regula falsi
// took 13 and 35: the bed near the unloading threshold is a sum of (λk − λ)^{3/2} terms that end one
// by one, on which regula falsi creeps.
// Which point of the final bracket to return: its middle, or its end on the side of a or of b (the
// root then lies between it and the other end given, never past it).
enum class BracketEnd { middle, side_of_a, side_of_b };

template <class F>
double bracketed_root(F&& f, double a, double b, double fa, double fb, int bits = 52,
                      BracketEnd end = BracketEnd::middle) {
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    if (!((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)))
        throw NumericalError(fmt::format("no root bracketed on [{:.15g}, {:.15g}] (f = {:g}, {:g})", a, b, fa, fb));
    if (a > b) {
        std::swap(a, b);
        std::swap(fa, fb);
        if (end != BracketEnd::middle) end = end == BracketEnd::side_of_a ? BracketEnd::side_of_b : BracketEnd::side_of_a;
    }
    std::uintmax_t iterations = 200;
    const auto bracket = boost::math::tools::toms748_solve(f, a, b, fa, fb,
                                                           boost::math::tools::eps_tolerance<double>(bits), iterations);
    if (end == BracketEnd::side_of_a) return bracket.first;
    if (end == BracketEnd::side_of_b) return bracket.second;
    return 0.5 * (bracket.first + bracket.second);
}

}  // namespace granpress::medium
