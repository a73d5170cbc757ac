#pragma once
// Root of a continuous function on a bracket [a, b] with f(a)·f(b) ≤ 0: the Illinois variant of
// regula falsi (superlinear, never leaves the bracket). Used by the algebraic oracle.
#include <cmath>

namespace granpress::medium {

template <class F>
double bracketed_root(F&& f, double a, double b, double fa, double fb, double tolerance = 1e-15) {
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        const double c = (a * fb - b * fa) / (fb - fa);
        const double fc = f(c);
        if (fc == 0.0 || std::abs(b - a) <= tolerance * std::max(1.0, std::abs(c))) return c;
        if ((fc > 0.0) == (fb > 0.0)) {
            b = c;
            fb = fc;
            if (side == -1) fa *= 0.5;
            side = -1;
        } else {
            a = c;
            fa = fc;
            if (side == 1) fb *= 0.5;
            side = 1;
        }
    }
    return (a * fb - b * fa) / (fb - fa);
}

}  // namespace granpress::medium
