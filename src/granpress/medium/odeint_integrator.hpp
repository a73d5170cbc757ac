#pragma once
// Boost.Odeint dense-output Dormand–Prince 5(4) behind the Integrator interface: the independent
// second integrator (DESIGN 1.6). Events are located on the dense output by the Illinois method;
// steps are clipped so that the integrator never steps past a breakpoint.
#include <memory>

#include "granpress/medium/ode_system.hpp"

namespace granpress::medium {

class OdeintIntegrator final : public Integrator {
public:
    explicit OdeintIntegrator(double relative_tolerance);
    ~OdeintIntegrator() override;
    OdeintIntegrator(const OdeintIntegrator&) = delete;
    OdeintIntegrator& operator=(const OdeintIntegrator&) = delete;

    void start(OdeSystem& system, double stretch0, const double* y0) override;
    AdvanceResult advance(double target, double* y) override;
    void root_flags(int* flags) const override;
    void add_stats(SolverStats& stats) const override;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace granpress::medium
