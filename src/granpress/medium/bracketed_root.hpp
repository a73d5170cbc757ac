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

// The same with a bisection step whenever two Illinois steps have not halved the bracket: regula falsi
// creeps when |f(a)| ≪ |f(b)| by many orders of magnitude (an event function ∝ (δ − δp)^{3/2} just
// after first touch against O(1) at the interval end), bisection bounds the work at ~2 log2(width/tol).
template <class F>
double safeguarded_root(F&& f, double a, double b, double fa, double fb, double tolerance = 1e-15) {
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    int side = 0;
    double width = std::abs(b - a);
    for (int it = 0; it < 300; ++it) {
        const bool bisect = it % 2 == 1 && std::abs(b - a) > 0.5 * width;
        if (it % 2 == 1) width = std::abs(b - a);
        double c = bisect ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
        if (!((c - a) * (c - b) <= 0.0)) c = 0.5 * (a + b);  // rounding put it outside the bracket
        const double fc = f(c);
        if (fc == 0.0 || std::abs(b - a) <= tolerance * std::max(1.0, std::abs(c))) return c;
        if ((fc > 0.0) == (fb > 0.0)) {
            b = c;
            fb = fc;
            if (side == -1 && !bisect) fa *= 0.5;
            side = -1;
        } else {
            a = c;
            fa = fc;
            if (side == 1 && !bisect) fb *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

}  // namespace granpress::medium
