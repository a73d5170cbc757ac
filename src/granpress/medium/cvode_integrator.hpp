#pragma once
// SUNDIALS CVODE (Adams–Moulton with fixed-point iteration: the system is not stiff, DESIGN 1.6)
// behind the Integrator interface. Every SUNDIALS handle is owned here and freed in the
// destructor; C++ exceptions are caught in the callbacks and rethrown after CVode returns; CVODE's
// own error text is kept for the NumericalError message.
#include <exception>
#include <memory>
#include <string>

#include "granpress/medium/ode_system.hpp"

namespace granpress::medium {

class CvodeIntegrator final : public Integrator {
public:
    CvodeIntegrator(double relative_tolerance, long max_steps = 200000);
    ~CvodeIntegrator() override;
    CvodeIntegrator(const CvodeIntegrator&) = delete;
    CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

    void start(OdeSystem& system, double stretch0, const double* y0) override;
    AdvanceResult advance(double target, double* y) override;
    AdvanceResult advance_output(double target, double stop, double* y) override;
    void root_flags(int* flags) const override;
    void forget_step_size() override;
    void add_stats(SolverStats& stats) const override;

    // Callbacks (public for the C trampolines only).
    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace granpress::medium
