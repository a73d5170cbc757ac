#pragma once
// The solver-agnostic problem interface (after Cantera's FuncEval): the problem says how many
// equations and event functions it has and how to evaluate them; the integrators (CVODE, Odeint)
// know nothing about granules. Independent variable: the stretch λ (DESIGN 1.6), integrated in
// either direction.
#include "granpress/medium/curve.hpp"

namespace granpress::medium {

class OdeSystem {
public:
    virtual ~OdeSystem() = default;
    virtual int size() const = 0;
    virtual int root_count() const = 0;
    // dy/dλ. Must not allocate; may throw (the integrators carry it across C boundaries safely).
    virtual void rhs(double stretch, const double* y, double* ydot) = 0;
    // Event functions g_i(λ, y); an event is a sign change of any of them.
    virtual void roots(double stretch, const double* y, double* g) = 0;
    // Which crossings count: +1 rising only, −1 falling only, 0 both. A mode switch leaves its new
    // event function at ≈ 0 moving away from zero; the direction keeps rounding from firing it again.
    virtual void root_directions(int* directions) const = 0;
    // Per-component absolute tolerance (may change with the phase: re-read at every start).
    virtual void absolute_tolerances(double* atol) const = 0;
};

struct AdvanceResult {
    double stretch = 0.0;  // where the integrator stopped
    bool root = false;     // stopped at an event before the target
};

class Integrator {
public:
    virtual ~Integrator() = default;
    // (Re)initialises at λ0 with y0: called at the start and after every mode switch.
    virtual void start(OdeSystem& system, double stretch0, const double* y0) = 0;
    // Integrates to `target` exactly (never past it: targets are breakpoints) or to the first event.
    // y receives the state where it stopped.
    virtual AdvanceResult advance(double target, double* y) = 0;
    // Output at `target` without stopping there (interpolated, if the integrator can), never
    // stepping past `stop` (the next breakpoint, at or beyond the target).
    virtual AdvanceResult advance_output(double target, double stop, double* y) {
        (void)stop;
        return advance(target, y);
    }
    // After a root: flags[i] ≠ 0 for every event function that changed sign there.
    virtual void root_flags(int* flags) const = 0;
    virtual void add_stats(SolverStats& stats) const = 0;
    // The next start() begins a different solution (another cohort): do not reuse the last step size.
    virtual void forget_step_size() {}
};

}  // namespace granpress::medium
