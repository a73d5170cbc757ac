#include "granpress/medium/odeint_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::medium {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;
using Stepper = odeint::dense_output_runge_kutta<odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>>>;

struct OdeintIntegrator::Impl {
    double relative_tolerance;
    OdeSystem* system = nullptr;
    Stepper stepper;
    State scratch, atol_scale;
    std::vector<double> g_old, g_new, g_mid;
    std::vector<int> flags, directions;
    // A crossing of g from a to b that counts for the direction d (CVODE's convention).
    bool crossing(std::size_t k, double a, double b) const {
        const int d = directions[k];
        const bool rising = a < 0.0 && b >= 0.0, falling = a > 0.0 && b <= 0.0;
        return d > 0 ? rising : d < 0 ? falling : (rising || falling);
    }
    double time = 0.0, direction = -1.0, initial_step = 0.0;
    long steps = 0, rhs = 0, starts = 0;
    bool fresh = true;

    void evaluate(const State& x, State& dxdt, double t) {
        ++rhs;
        system->rhs(t, x.data(), dxdt.data());
    }
};

OdeintIntegrator::OdeintIntegrator(double relative_tolerance) : impl_(std::make_unique<Impl>()) {
    impl_->relative_tolerance = relative_tolerance;
}
OdeintIntegrator::~OdeintIntegrator() = default;

void OdeintIntegrator::start(OdeSystem& system, double stretch0, const double* y0) {
    Impl& m = *impl_;
    m.system = &system;
    const int n = system.size();
    m.scratch.assign(y0, y0 + n);
    m.atol_scale.resize(static_cast<std::size_t>(n));
    system.absolute_tolerances(m.atol_scale.data());
    // Odeint takes one absolute tolerance: the smallest of the per-component ones, so that no
    // component is integrated more loosely than CVODE integrates it.
    const double atol = *std::min_element(m.atol_scale.begin(), m.atol_scale.end());
    m.stepper = odeint::make_dense_output(atol, m.relative_tolerance, odeint::runge_kutta_dopri5<State>());
    m.time = stretch0;
    m.fresh = true;
    ++m.starts;
    const int r = system.root_count();
    m.g_old.resize(static_cast<std::size_t>(r));
    m.g_new.resize(static_cast<std::size_t>(r));
    m.g_mid.resize(static_cast<std::size_t>(r));
    m.flags.assign(static_cast<std::size_t>(r), 0);
    m.directions.assign(static_cast<std::size_t>(r), 0);
    if (r) system.root_directions(m.directions.data());
}

AdvanceResult OdeintIntegrator::advance(double target, double* y) {
    Impl& m = *impl_;
    auto rhs = [&m](const State& x, State& dxdt, double t) { m.evaluate(x, dxdt, t); };
    const double span = target - m.time;
    if (std::abs(span) <= 1e-14 * std::max(1.0, std::abs(target))) {
        std::copy(m.scratch.begin(), m.scratch.end(), y);
        return {target, false};
    }
    m.direction = span > 0.0 ? 1.0 : -1.0;
    const int r = static_cast<int>(m.g_old.size());
    if (m.fresh) {
        const double step = m.direction * std::min(std::abs(span), 1e-6);
        m.stepper.initialize(m.scratch, m.time, step);
        m.fresh = false;
        if (r) m.system->roots(m.time, m.scratch.data(), m.g_old.data());
    }
    long steps_here = 0;  // a guard per call: the step total grows with the number of cohorts
    for (;;) {
        // Clip the step to the target: re-initialising with the remaining span keeps the stepper
        // from integrating across a breakpoint with stale modes.
        const double remaining = target - m.stepper.current_time();
        if (std::abs(m.stepper.current_time_step()) > std::abs(remaining))
            m.stepper.initialize(m.stepper.current_state(), m.stepper.current_time(), remaining);
        const auto [t0, t1] = m.stepper.do_step(rhs);
        ++m.steps;
        ++steps_here;
        if (!std::isfinite(m.stepper.current_state()[0]))
            throw NumericalError(fmt::format("Odeint: the state is not finite at stretch {:.10g}", t1));
        bool crossed = false;
        if (r) {
            m.system->roots(t1, m.stepper.current_state().data(), m.g_new.data());
            for (int i = 0; i < r; ++i) {
                const auto k = static_cast<std::size_t>(i);
                if (m.crossing(k, m.g_old[k], m.g_new[k])) crossed = true;
            }
        }
        if (crossed) {
            // Earliest root by bisection on the dense output: shrink [a, b] while some g changes sign on it.
            double a = t0, b = t1;
            std::vector<double>& ga = m.g_old;
            for (int it = 0; it < 200 && std::abs(b - a) > 1e-15 * std::max(1.0, std::abs(b)); ++it) {
                const double mid = 0.5 * (a + b);
                m.stepper.calc_state(mid, m.scratch);
                m.system->roots(mid, m.scratch.data(), m.g_mid.data());
                bool left = false;
                for (int i = 0; i < r; ++i) {
                    const auto k = static_cast<std::size_t>(i);
                    if (m.crossing(k, ga[k], m.g_mid[k])) left = true;
                }
                if (left) {
                    b = mid;
                    m.g_new = m.g_mid;
                } else {
                    a = mid;
                    ga = m.g_mid;
                }
            }
            for (int i = 0; i < r; ++i) {
                const auto k = static_cast<std::size_t>(i);
                m.flags[k] = m.crossing(k, ga[k], m.g_new[k]) ? 1 : 0;
            }
            m.stepper.calc_state(b, m.scratch);
            m.time = b;
            m.fresh = true;  // the driver re-initialises after handling the event
            std::copy(m.scratch.begin(), m.scratch.end(), y);
            return {b, true};
        }
        m.g_old.swap(m.g_new);
        if (t1 == target || std::abs(target - t1) <= 1e-15 * std::abs(target)) {
            m.time = target;
            m.scratch = m.stepper.current_state();
            std::copy(m.scratch.begin(), m.scratch.end(), y);
            return {target, false};
        }
        if (steps_here > 1'000'000) throw NumericalError(fmt::format("Odeint: too many steps near stretch {:.10g}", t1));
    }
}

void OdeintIntegrator::root_flags(int* flags) const { std::copy(impl_->flags.begin(), impl_->flags.end(), flags); }

void OdeintIntegrator::add_stats(SolverStats& stats) const {
    stats.steps += impl_->steps;
    stats.rhs_evaluations += impl_->rhs;
    stats.reinitialisations += impl_->starts;
}

}  // namespace granpress::medium
