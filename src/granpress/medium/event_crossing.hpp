#pragma once
// Where a cohort's event function first reaches its event side on a scan interval: slip onset and
// re-stick of the cohort-wise path (cohort_paths.cpp). Pure templates, no state.
#include <algorithm>
#include <cmath>

namespace granpress::medium {

// The event on (a, b]: g(b) > 0 is the event side, and g ≤ 0 just after a (a mode switch, where
// g(a) = 0, or a stretch where no event was due). Every event function here is monotone or unimodal
// between breakpoints (DESIGN 1.6 kinematics: tan θ and kn/kt are monotone in λ within a branch), so
// this one sign change is the root. Illinois steps with a bisection whenever two steps have not halved
// the bracket (g ∝ (δ − δp)^{3/2} just after first touch makes plain regula falsi creep), never leaving
// the bracket. Returns the first stretch found on the event side: the event is certain there.
template <class G>
double first_crossing(G&& g, double a, double b, double gb) {
    double ga = std::min(g(a), 0.0);
    int side = 0;
    double width = std::abs(b - a);
    for (int it = 0; it < 400 && std::abs(b - a) > 1e-15 * std::max(1.0, std::abs(b)); ++it) {
        const bool bisect = ga == 0.0 || (it % 2 == 1 && std::abs(b - a) > 0.5 * width);
        if (it % 2 == 1) width = std::abs(b - a);
        double c = bisect ? 0.5 * (a + b) : (a * gb - b * ga) / (gb - ga);
        if (!((c - a) * (c - b) < 0.0)) c = 0.5 * (a + b);
        if (c == a || c == b) break;
        const double gc = g(c);
        if (gc > 0.0) {
            b = c;
            gb = gc;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = c;
            ga = std::min(gc, 0.0);
            if (side == 1) gb *= 0.5;
            side = 1;
        }
    }
    return b;
}

// The same event for a function whose slope comes with its value (g returns {g, dg/dλ}): Newton steps
// from b, the event side, kept inside the bracket, with a bisection whenever a step would leave it or
// has not halved the step before (Numerical Recipes' rtsafe). Converging from one side, the bracket
// does not shrink from the other: once the Newton correction is below the tolerance the answer is b if
// the last point is on the event side, else the point half a tolerance past the root. It takes no value
// at a, which the bracket has as g ≤ 0.
template <class G>
double first_crossing_newton(G&& g, double a, double b, double gb, double slope_b) {
    double x = b, gx = gb, slope = slope_b;
    double step = std::abs(b - a), previous_step = step;
    for (int it = 0; it < 400; ++it) {
        const double tolerance = 1e-15 * std::max(1.0, std::abs(b));
        if (!(std::abs(b - a) > tolerance)) break;
        const double correction = gx / slope;
        double c = x - correction;
        if (std::abs(correction) <= 0.5 * tolerance) {
            if (gx > 0.0) break;  // x is b
            c += std::copysign(0.5 * tolerance, b - a);
        } else if ((c - a) * (c - b) < 0.0 && 2.0 * std::abs(correction) <= previous_step) {
            previous_step = step;
            step = std::abs(correction);
        } else {
            previous_step = step;
            step = 0.5 * std::abs(b - a);
            c = 0.5 * (a + b);
        }
        if (c == a || c == b || !((c - a) * (c - b) < 0.0)) break;
        const auto [gc, sc] = g(c);
        if (gc > 0.0) b = c;
        else a = c;
        x = c;
        gx = gc;
        slope = sc;
    }
    return b;
}

}  // namespace granpress::medium
