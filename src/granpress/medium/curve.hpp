#pragma once
// A compression curve of the medium and what it is asked to do: the protocol of DESIGN 1.6
// (load to a target pressure or density, unload until the axial pressure falls below 1e-4 of its
// peak, optional reload to the same target) and its result, solver-independent.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "granpress/medium/die_wall.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::medium {

enum class Phase : std::uint8_t { load, unload, reload };
inline constexpr const char* phase_name(Phase p) {
    return p == Phase::load ? "load" : p == Phase::unload ? "unload" : "reload";
}

// algebraic: the frictionless closed form (the oracle); cvode, odeint: the whole-bed ODE integrated
// by SUNDIALS CVODE or Boost.Odeint; cohortwise: every cohort's closed-form stick/slip solution with
// its own events, summed on the nodes (cohortwise_phase.hpp), with or without friction.
enum class IntegratorKind { algebraic, cvode, odeint, cohortwise };
inline constexpr const char* integrator_name(IntegratorKind k) {
    switch (k) {
    case IntegratorKind::algebraic: return "algebraic";
    case IntegratorKind::cvode: return "cvode";
    case IntegratorKind::odeint: return "odeint";
    case IntegratorKind::cohortwise: return "cohortwise";
    }
    return "?";
}
// The integrator named on a command line or in a card (nullopt: no such name).
inline std::optional<IntegratorKind> integrator_from_name(std::string_view name) {
    for (IntegratorKind k : {IntegratorKind::cohortwise, IntegratorKind::cvode, IntegratorKind::odeint,
                             IntegratorKind::algebraic})
        if (name == integrator_name(k)) return k;
    return std::nullopt;
}

struct CurveRequest {
    std::optional<double> target_pressure;  // upper-punch pressure at which loading stops, Pa
    std::optional<double> target_density;   // or the relative density
    bool unload = true;
    bool reload = false;
    int points = 100;  // output points per phase (the events and phase ends are added)
    DieColumn die;     // die-wall friction (Janssen); diameter 0 = none
    double relative_tolerance = 1e-8;  // integrators (CVODE, Odeint); cohortwise is exact to rounding
    // With friction: integrate each cohort alone (they are independent under strain control) and
    // locate the stop with the whole bed only on the bracketing output interval. false: the whole
    // bed as one system throughout (the reference path; its cost grows as cohorts² × events).
    bool cohort_by_cohort = true;
};

struct CurvePoint {
    Phase phase = Phase::load;
    double stretch = 1.0;           // λ = H/H0
    double relative_density = 0.0;  // D = D0/λ
    double axial_pressure = 0.0;    // σzz of the medium (the column mean), Pa
    double radial_pressure = 0.0;   // σrr: die-wall pressure, Pa
    double upper_punch_pressure = 0.0, lower_punch_pressure = 0.0;  // Pa
    double coordination_number = 0.0;
    double fraction_elastic = 0.0, fraction_plastic = 0.0, fraction_unloading = 0.0, fraction_capped = 0.0,
           fraction_separated = 0.0;
    double fraction_sliding = 0.0;  // share of the force-carrying contacts that slip (friction only)
    // ∫ P_upper d(H0 − H) / H0: work per initial bed volume, J/m³. Integrated by the ODE on the
    // whole-bed path; trapezoid rule on the output points for the algebraic solver and for
    // frictional phases integrated cohort by cohort (exact again from the last point before a stop).
    double punch_work = 0.0;
};

struct SolverStats {
    std::string name;
    long steps = 0;            // integrator steps; cohortwise: cohort advances over scan intervals
    long rhs_evaluations = 0;  // right-hand sides; cohortwise: nodes of the loading stick quadrature
    long events = 0;              // roots located (slip onset, re-stick, stop conditions)
    long breakpoints = 0;         // closed-form onset / cap / contact-loss stretches visited
    long reinitialisations = 0;   // integrator restarts at mode switches
};

struct Curve {
    std::vector<CurvePoint> points;
    SolverStats stats;
    double peak_stretch = 1.0;     // λ at the end of loading
    double peak_pressure = 0.0;    // upper-punch pressure there
    double unload_end_stretch = 1.0;  // λ where unloading ended (1e-4 of peak)
    std::vector<std::string> warnings;
    // Tangential force of every cohort at the end of loading (integrators only; the cohort order of
    // MediumModel::cohorts), for checks against the 1-D quadrature and for DEM comparisons.
    std::vector<double> peak_tangential_force;
};

// Stops when loading cannot reach the target (above the density the model allows).
inline constexpr double max_modelled_density = 1.5;

// Frictionless evaluation in closed form: with μ = 0 every cohort's state is algebraic in
// (λ, min λ so far), so the whole curve is too. The oracle for both integrators. Throws
// InputError if the material has friction (use an integrator) or the target is unreachable.
Curve algebraic_curve(const MediumModel& model, const CurveRequest& request);

template <class Real>
struct BasicBedStress;
using BedStress = BasicBedStress<double>;

// The output point of a bed state: stress and regime shares from the medium, punch pressures
// from the die column. Every solver builds its points here.
CurvePoint curve_point(Phase phase, double stretch, double initial_density, const BedStress& bed,
                       const PunchPressures& punch);
// The frictionless bed at stretch λ after the stretch had fallen to min_stretch (≤ λ).
BedStress frictionless_bed(const MediumModel& model, double stretch, double min_stretch);

// The phase-end guesses that place every solver's output grid (phase_grid.hpp): where frictionless
// loading from D0 reaches the request's target (the target density in closed form, or the target
// pressure by a bracketed root; InputError when the target lies beyond D = max_modelled_density), and
// where frictionless unloading from `peak_stretch` falls to `threshold` (upper-punch pressure). Roots to
// 24 bits (λ to ~6e-8: enough to place a grid; the phases end at their own roots), on the far side of
// the phase end.
double loading_end_guess(const MediumModel& model, const CurveRequest& request, const DieColumn& die);
double unloading_end_guess(const MediumModel& model, const DieColumn& die, double peak_stretch, double threshold);

// Any solver: algebraic (frictionless only), CVODE, Odeint or cohortwise.
Curve run_curve(const MediumModel& model, const CurveRequest& request, IntegratorKind kind);

}  // namespace granpress::medium
