// The two integrators behind the solver-agnostic interface, on problems with known answers, and
// the C boundary of CVODE: exceptions are carried across, CVODE's own error text reaches the user.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "granpress/core/error.hpp"
#include "granpress/medium/cvode_integrator.hpp"
#include "granpress/medium/odeint_integrator.hpp"

using namespace granpress;
using namespace granpress::medium;

namespace {

// y' = −y, event y − 1/2 (falling): y = e^{−t}, event at t = ln 2.
struct Decay final : OdeSystem {
    int size() const override { return 1; }
    int root_count() const override { return 1; }
    void rhs(double, const double* y, double* ydot) override { ydot[0] = -y[0]; }
    void roots(double, const double* y, double* g) override { g[0] = y[0] - 0.5; }
    void absolute_tolerances(double* atol) const override { atol[0] = 1e-14; }
    void root_directions(int* d) const override { d[0] = -1; }
};

struct Throwing final : OdeSystem {
    int size() const override { return 1; }
    int root_count() const override { return 0; }
    void rhs(double t, const double*, double* ydot) override {
        if (t > 0.5) throw std::runtime_error("right-hand side refused");
        ydot[0] = 1.0;
    }
    void roots(double, const double*, double*) override {}
    void absolute_tolerances(double* atol) const override { atol[0] = 1e-10; }
    void root_directions(int*) const override {}
};

struct NotANumber final : OdeSystem {
    int size() const override { return 1; }
    int root_count() const override { return 0; }
    void rhs(double t, const double*, double* ydot) override {
        ydot[0] = t > 0.25 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    }
    void roots(double, const double*, double*) override {}
    void absolute_tolerances(double* atol) const override { atol[0] = 1e-10; }
    void root_directions(int*) const override {}
};

std::unique_ptr<Integrator> make(int which) {
    if (which == 0) return std::make_unique<CvodeIntegrator>(1e-10);
    return std::make_unique<OdeintIntegrator>(1e-10);
}

}  // namespace

TEST_CASE("both integrators: exponential decay and its event at ln 2, in either direction", "[medium][integrators]") {
    for (int which : {0, 1}) {
        INFO((which == 0 ? "cvode" : "odeint"));
        Decay forward;
        auto integrator = make(which);
        double y = 1.0;
        integrator->start(forward, 0.0, &y);
        AdvanceResult r = integrator->advance(2.0, &y);
        REQUIRE(r.root);
        CHECK(r.stretch == Approx(std::log(2.0)).epsilon(1e-9));
        CHECK(y == Approx(0.5).epsilon(1e-9));
        int flag = 0;
        integrator->root_flags(&flag);
        CHECK(flag != 0);
        integrator->start(forward, r.stretch, &y);
        r = integrator->advance(2.0, &y);
        CHECK_FALSE(r.root);  // falling only: the event does not fire again
        CHECK(y == Approx(std::exp(-2.0)).epsilon(1e-8));
        // Backwards in the independent variable, as loading runs in λ.
        y = std::exp(-2.0);
        integrator->start(forward, 2.0, &y);
        r = integrator->advance(1.0, &y);
        CHECK_FALSE(r.root);
        CHECK(y == Approx(std::exp(-1.0)).epsilon(1e-8));
    }
}

TEST_CASE("CVODE: a C++ exception in the right-hand side crosses the C boundary safely", "[medium][integrators]") {
    Throwing system;
    CvodeIntegrator integrator(1e-8);
    double y = 0.0;
    integrator.start(system, 0.0, &y);
    CHECK_THROWS_WITH(integrator.advance(1.0, &y), "right-hand side refused");
}

TEST_CASE("CVODE: a failing solve is a NumericalError carrying CVODE's own reason", "[medium][integrators]") {
    NotANumber system;
    CvodeIntegrator integrator(1e-8);
    double y = 0.0;
    integrator.start(system, 0.0, &y);
    try {
        integrator.advance(1.0, &y);
        FAIL("CVODE should have failed on a NaN right-hand side");
    } catch (const NumericalError& e) {
        const std::string message = e.what();
        CHECK_THAT(message, Catch::Contains("CVODE") && Catch::Contains("CV_"));
        CHECK_THAT(message, Catch::Contains("CVODE::CVode"));  // the text of CVODE's error handler
    }
}
