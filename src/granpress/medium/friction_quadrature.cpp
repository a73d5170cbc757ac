#include "granpress/medium/friction_quadrature.hpp"

#include <cmath>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "granpress/medium/bed_state.hpp"

namespace granpress::medium {
namespace {

struct Context {
    const PairType* pair;
    const Cohort* cohort;
};

CohortPoint at(const Context& c, double stretch) { return evaluate_cohort(*c.pair, *c.cohort, {}, stretch); }

double stick_rate(double stretch, void* data) {  // kt du/dλ: T grows as λ falls
    const CohortPoint p = at(*static_cast<Context*>(data), stretch);
    return p.tangential_stiffness * p.slip_rate;
}

// > 0 where sticking keeps T inside the cone on loading: μ kn |dδ/dλ| > kt |du/dλ|.
double stick_margin(const Context& c, double stretch) {
    const CohortPoint p = at(c, stretch);
    const double mu = c.pair->law.tangential.friction;
    const double ratio = p.tangential_stiffness > 0.0 ? p.normal.stiffness / p.tangential_stiffness
                                                      : c.pair->elastic_stiffness_ratio;
    return mu * ratio * (-p.overlap_rate) - p.slip_rate;
}

double quadrature(Context& c, double lo, double hi, gsl_integration_workspace* w) {
    gsl_function f{stick_rate, &c};
    double result = 0.0, error = 0.0;
    gsl_integration_qag(&f, lo, hi, 0.0, 1e-12, 200, GSL_INTEG_GAUSS21, w, &result, &error);
    return result;
}

}  // namespace

double monotone_loading_tangential_force(const PairType& pair, const Cohort& cohort, double stretch) {
    Context c{&pair, &cohort};
    const double onset = cohort.touch_stretch;
    if (!(stretch < onset)) return 0.0;
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
    const double mu = pair.law.tangential.friction;
    const int steps = 4000;
    const double h = (onset - stretch) / steps;
    bool stick = stick_margin(c, onset - 1e-11) > 0.0;
    double force = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double from = onset - i * h, to = i == steps - 1 ? stretch : onset - (i + 1) * h;
        if (stick) {
            const double next = force + quadrature(c, to, from, w);
            const double limit = mu * at(c, to).normal.force;
            if (next <= limit) {
                force = next;
                continue;
            }
            // Slip onset inside the step: bisection on T_stick(x) − μ Fn(x).
            double a = from, b = to;
            for (int it = 0; it < 100; ++it) {
                const double x = 0.5 * (a + b);
                if (force + quadrature(c, x, from, w) > mu * at(c, x).normal.force) b = x;
                else a = x;
            }
            stick = false;
            // Slid from b on; it may re-stick later in this same step.
            if (stick_margin(c, to) > 0.0) {
                double p = b, q = to;
                for (int it = 0; it < 100; ++it) {
                    const double x = 0.5 * (p + q);
                    if (stick_margin(c, x) > 0.0) q = x;
                    else p = x;
                }
                force = mu * at(c, q).normal.force + quadrature(c, to, q, w);
                stick = true;
            } else {
                force = mu * at(c, to).normal.force;
            }
        } else {
            if (stick_margin(c, to) <= 0.0) {
                force = mu * at(c, to).normal.force;
                continue;
            }
            // Re-stick inside the step (also at the cap, where kn jumps): bisection on the margin.
            double a = from, b = to;
            for (int it = 0; it < 100; ++it) {
                const double x = 0.5 * (a + b);
                if (stick_margin(c, x) > 0.0) b = x;
                else a = x;
            }
            force = mu * at(c, b).normal.force + quadrature(c, to, b, w);
            stick = true;
            if (force > mu * at(c, to).normal.force) {  // slid again before the step ended
                force = mu * at(c, to).normal.force;
                stick = false;
            }
        }
    }
    gsl_integration_workspace_free(w);
    gsl_set_error_handler(previous);
    return force;
}

}  // namespace granpress::medium
