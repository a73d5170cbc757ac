#include "granpress/medium/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::medium {

struct CvodeIntegrator::Impl {
    double relative_tolerance;
    long max_steps;
    SUNContext context = nullptr;
    void* memory = nullptr;
    N_Vector state = nullptr, tolerances = nullptr;
    SUNNonlinearSolver solver = nullptr;
    OdeSystem* system = nullptr;
    int size = 0, roots = 0;
    double time = 0.0;
    std::exception_ptr pending;  // an exception thrown inside a callback, rethrown after CVode returns
    std::string last_error;      // CVODE's own message
    long steps = 0, rhs = 0, starts = 0;
    double initial_step = 0.0;
    bool forget_step = false;
    double stop = std::numeric_limits<double>::quiet_NaN();  // the stop time CVODE holds

    void free_solver() {
        if (memory) CVodeFree(&memory);
        if (solver) SUNNonlinSolFree(solver);
        if (state) N_VDestroy(state);
        if (tolerances) N_VDestroy(tolerances);
        memory = nullptr;
        solver = nullptr;
        state = tolerances = nullptr;
    }
    void accumulate() {
        if (!memory) return;
        long n = 0;
        if (CVodeGetNumSteps(memory, &n) == CV_SUCCESS) steps += n;
        if (CVodeGetNumRhsEvals(memory, &n) == CV_SUCCESS) rhs += n;
    }
    [[noreturn]] void fail(const char* call, int flag) {
        if (pending) {
            auto e = pending;
            pending = nullptr;
            std::rethrow_exception(e);
        }
        // CVodeGetReturnFlagName returns a malloc'd string that the caller frees.
        std::unique_ptr<char, decltype(&std::free)> flag_name(CVodeGetReturnFlagName(flag), &std::free);
        throw NumericalError(fmt::format("CVODE {} failed at stretch {:.10g} ({}): {}", call, time,
                                         flag_name ? flag_name.get() : "?",
                                         last_error.empty() ? "no message" : last_error));
    }
    void check(const char* call, int flag) {
        if (flag < 0) fail(call, flag);
    }
    std::vector<int> directions;
    void set_directions() {
        if (roots == 0) return;
        directions.resize(static_cast<std::size_t>(roots));
        system->root_directions(directions.data());
        check("CVodeSetRootDirection", CVodeSetRootDirection(memory, directions.data()));
    }
};

namespace {

int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* data) noexcept {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(data);
    try {
        impl->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    } catch (...) {
        impl->pending = std::current_exception();  // never let C++ unwind through CVODE
        return -1;                                  // unrecoverable
    }
}

int root_trampoline(realtype t, N_Vector y, realtype* g, void* data) noexcept {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(data);
    try {
        impl->system->roots(t, N_VGetArrayPointer(y), g);
        return 0;
    } catch (...) {
        impl->pending = std::current_exception();
        return -1;
    }
}

void error_trampoline(int code, const char* module, const char* function, char* message, void* data) noexcept {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(data);
    try {
        impl->last_error = fmt::format("{} in {}::{} (code {})", message ? message : "", module ? module : "",
                                       function ? function : "", code);
    } catch (...) {
    }
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(double relative_tolerance, long max_steps) : impl_(std::make_unique<Impl>()) {
    impl_->relative_tolerance = relative_tolerance;
    impl_->max_steps = max_steps;
    if (SUNContext_Create(nullptr, &impl_->context) != 0) throw NumericalError("CVODE: cannot create a SUNDIALS context");
}

CvodeIntegrator::~CvodeIntegrator() {
    impl_->free_solver();
    if (impl_->context) SUNContext_Free(&impl_->context);
}

void CvodeIntegrator::start(OdeSystem& system, double stretch0, const double* y0) {
    Impl& m = *impl_;
    const bool same_system = m.system == &system;
    m.system = &system;
    m.time = stretch0;
    ++m.starts;
    const int n = system.size();
    if (m.memory && n == m.size && system.root_count() == m.roots) {
        // Same problem, new mode: CVodeReInit keeps the allocations (DESIGN 1.6: reinit at mode switches).
        m.accumulate();
        double last_step = 0.0;
        CVodeGetLastStep(m.memory, &last_step);
        std::copy(y0, y0 + n, N_VGetArrayPointer(m.state));
        m.check("CVodeReInit", CVodeReInit(m.memory, stretch0, m.state));
        m.stop = std::numeric_limits<double>::quiet_NaN();  // set again before the next step
        // Restart near the last step size rather than from CVODE's tiny first-step estimate:
        // the solution is smooth across a mode switch except in the one cohort that switched.
        // Signed at the first advance (the direction may flip). A different system (the next
        // cohort) may start singular (T ~ (λ0 − λ)^{3/2} at first touch): let CVODE estimate it.
        m.initial_step = same_system && !m.forget_step ? 0.1 * std::abs(last_step) : 0.0;
        m.forget_step = false;
        if (m.initial_step == 0.0) m.check("CVodeSetInitStep", CVodeSetInitStep(m.memory, 0.0));  // estimate
        system.absolute_tolerances(N_VGetArrayPointer(m.tolerances));
        m.check("CVodeSVtolerances", CVodeSVtolerances(m.memory, m.relative_tolerance, m.tolerances));
        m.set_directions();
        return;
    }
    m.accumulate();
    m.free_solver();
    m.size = n;
    m.roots = system.root_count();
    m.state = N_VNew_Serial(n, m.context);
    m.tolerances = N_VNew_Serial(n, m.context);
    if (!m.state || !m.tolerances) throw NumericalError("CVODE: cannot allocate vectors");
    std::copy(y0, y0 + n, N_VGetArrayPointer(m.state));
    system.absolute_tolerances(N_VGetArrayPointer(m.tolerances));
    m.stop = std::numeric_limits<double>::quiet_NaN();
    m.memory = CVodeCreate(CV_ADAMS, m.context);
    if (!m.memory) throw NumericalError("CVODE: CVodeCreate failed");
    m.check("CVodeSetErrHandlerFn", CVodeSetErrHandlerFn(m.memory, error_trampoline, &m));
    m.check("CVodeInit", CVodeInit(m.memory, rhs_trampoline, stretch0, m.state));
    m.check("CVodeSetUserData", CVodeSetUserData(m.memory, &m));
    m.check("CVodeSVtolerances", CVodeSVtolerances(m.memory, m.relative_tolerance, m.tolerances));
    m.solver = SUNNonlinSol_FixedPoint(m.state, 0, m.context);
    if (!m.solver) throw NumericalError("CVODE: cannot create the fixed-point solver");
    m.check("CVodeSetNonlinearSolver", CVodeSetNonlinearSolver(m.memory, m.solver));
    m.check("CVodeSetMaxNumSteps", CVodeSetMaxNumSteps(m.memory, m.max_steps));
    m.check("CVodeSetMaxErrTestFails", CVodeSetMaxErrTestFails(m.memory, 20));
    if (m.roots > 0) m.check("CVodeRootInit", CVodeRootInit(m.memory, m.roots, root_trampoline));
    m.set_directions();
}

AdvanceResult CvodeIntegrator::advance(double target, double* y) { return advance_output(target, target, y); }

AdvanceResult CvodeIntegrator::advance_output(double target, double stop, double* y) {
    Impl& m = *impl_;
    if (std::abs(target - m.time) <= 1e-14 * std::max(1.0, std::abs(target))) {  // already there (an event at a breakpoint)
        const double* data = N_VGetArrayPointer(m.state);
        std::copy(data, data + m.size, y);
        return {target, false};
    }
    if (m.initial_step > 0.0) {
        const double span = target - m.time;
        m.check("CVodeSetInitStep", CVodeSetInitStep(m.memory, std::copysign(std::min(m.initial_step, 0.5 * std::abs(span)), span)));
        m.initial_step = 0.0;
    }
    // Never step past the stop: stops are breakpoints where the right-hand side has kinks. Between
    // stops CVODE interpolates the output (CV_NORMAL) instead of shortening its steps.
    if (stop != m.stop) {
        m.check("CVodeSetStopTime", CVodeSetStopTime(m.memory, stop));
        m.stop = stop;
    }
    double reached = m.time;
    const int flag = CVode(m.memory, target, m.state, &reached, CV_NORMAL);
    if (m.pending || flag < 0) {
        m.time = reached;
        m.fail("CVode", flag);
    }
    m.time = reached;
    const double* data = N_VGetArrayPointer(m.state);
    std::copy(data, data + m.size, y);
    if (flag == CV_ROOT_RETURN) return {reached, true};
    m.time = target;
    return {target, false};
}

void CvodeIntegrator::forget_step_size() { impl_->forget_step = true; }

void CvodeIntegrator::root_flags(int* flags) const {
    if (CVodeGetRootInfo(impl_->memory, flags) != CV_SUCCESS) std::fill(flags, flags + impl_->roots, 0);
}

void CvodeIntegrator::add_stats(SolverStats& stats) const {
    Impl& m = *impl_;
    long steps = m.steps, rhs = m.rhs, n = 0;
    if (m.memory && CVodeGetNumSteps(m.memory, &n) == CV_SUCCESS) steps += n;
    if (m.memory && CVodeGetNumRhsEvals(m.memory, &n) == CV_SUCCESS) rhs += n;
    stats.steps += steps;
    stats.rhs_evaluations += rhs;
    stats.reinitialisations += m.starts;
}

}  // namespace granpress::medium
