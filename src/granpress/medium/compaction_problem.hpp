#pragma once
// Die compaction of the effective medium as an ODE in the stretch λ (DESIGN 1.6). The normal state
// of every cohort is algebraic (closed form in λ and the history at the phase start); the state
// vector holds the punch work and one tangential variable per cohort:
//   loading and reloading: the tangential force T itself, stick rate dT/dλ = −kt du/dλ;
//   unloading: ξ = T/kt (kt falls with the contact radius; the incremental law of DESIGN 1.4 scales
//   T by kt_new/kt_old, which is exactly dξ = −du: regular as kt → 0 at contact loss).
// Sliding cohorts hold T = ±μ Fn algebraically (their state is not integrated). Modes change only
// at events and closed-form breakpoints (driver), never inside the right-hand side.
#include <cstdint>
#include <type_traits>
#include <vector>

#include "granpress/contact/normal.hpp"
#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/curve.hpp"
#include "granpress/medium/ode_system.hpp"

namespace granpress::medium {

// The tangential mode a cohort has while in contact (out of contact T = 0 whatever the mode).
enum class TangentialMode : std::uint8_t { stick, slip_forward, slip_backward };

// Unloading keeps each sticking cohort's state as ξ = T/kt, loading and reloading as T (DESIGN 1.6).
inline bool unloading_form(Phase p) { return p == Phase::unload; }

class CompactionProblem final : public OdeSystem {
public:
    CompactionProblem(const MediumModel& model, const DieColumn& die);

    // Frictionless, the tangential variables are absent: only the punch work is integrated.
    int size() const override { return 1 + (frictional_ ? cohort_count_ : 0); }
    int root_count() const override { return 1 + (frictional_ ? 2 * cohort_count_ : 0); }
    void rhs(double stretch, const double* y, double* ydot) override;
    void roots(double stretch, const double* y, double* g) override;
    void absolute_tolerances(double* atol) const override;
    void root_directions(int* directions) const override;

    // Starts a phase at `stretch` (the state y is converted in place between the T and ξ forms,
    // histories are advanced to the reversal point, modes re-decided for the new direction).
    void begin_phase(Phase phase, double stretch, double* y);
    // The stop event: upper-punch pressure reaches this value (0: none).
    void set_stop_pressure(double pressure) { stop_pressure_ = pressure; }
    // Closed-form stretches in the phase's direction up to `limit` where a cohort reaches the cap
    // (the one discontinuity of kn while loading), sorted in the direction of motion. Onset,
    // contact loss and yield stretches are closed form too but need no stop (continuous there).
    std::vector<double> breakpoints(double stretch, double limit) const;
    // Re-decides modes just past `stretch` (after a breakpoint or event); returns true if any changed.
    bool update_modes(double stretch, double* y);
    // Applies the events flagged by the integrator at `stretch`.
    void apply_events(const int* flags, double stretch, double* y);

    // One cohort at a time (the cohorts are independent under strain control; only the stop
    // condition couples them): y is the full state vector, only y[1 + k] is read or written.
    std::size_t cohort_count() const { return model_.cohorts.size(); }
    double orientation_cosine(std::size_t k) const { return model_.cohorts[k].orientation_cosine; }
    void cohort_rhs(std::size_t k, double stretch, const double* y, double* rate) const;
    void cohort_roots(std::size_t k, double stretch, const double* y, double* g2) const;
    void cohort_directions(std::size_t k, int* directions2) const;
    void cohort_breakpoints(std::size_t k, double stretch, double limit, std::vector<double>& out) const;
    bool update_mode(std::size_t k, double stretch, double* y);
    void apply_event(std::size_t k, int onset_forward, int onset_backward, double stretch, double* y);
    double tangential_tolerance(std::size_t k) const;
    const std::vector<TangentialMode>& modes() const { return mode_; }
    void set_modes(const std::vector<TangentialMode>& modes) { mode_ = modes; }
    void set_mode(std::size_t k, TangentialMode mode) { mode_[k] = mode; }
    // The normal history of a cohort at the start of the current phase (exact through the phase).
    const contact::NormalHistory& history(std::size_t k) const { return history_[k]; }
    // The smallest stretch reached before the current phase.
    double min_stretch() const { return min_stretch_; }
    // > 0 when sticking is admissible for a cohort at p sliding in direction `sign` (±1).
    double restick_margin(std::size_t k, const CohortPoint& p, double sign) const;

    const MediumModel& model() const { return model_; }
    bool frictional() const { return frictional_; }
    Phase phase() const { return phase_; }
    double direction() const { return direction_; }
    // Full bulk state for output (allocation-free).
    CurvePoint point(double stretch, const double* y) const;
    // Tangential force of every cohort (0 for those out of contact) into `out` (size: cohorts).
    void tangential_forces(double stretch, const double* y, double* out) const;
    TangentialMode mode(std::size_t cohort) const { return mode_[cohort]; }
    // Upper-punch pressure only (cheaper: no output fields).
    double upper_pressure(double stretch, const double* y) const;

private:
    double tangential_force(std::size_t k, const CohortPoint& p, const double* y) const;
    bool in_contact(std::size_t k, const CohortPoint& p) const;
    // update_mode with the cohort's orientation node just past `stretch` already at hand.
    bool update_mode(std::size_t k, double stretch, double* y, const OrientationPoint& ahead);
    void cohort_terms(std::size_t k, const CohortPoint& p, bool contact, const double* y, double* rate, double* g2) const;
    BedStress bed(double stretch, const double* y, double& sliding, double* ydot = nullptr, double* g = nullptr) const;

    const MediumModel& model_;
    DieColumn die_;
    int cohort_count_;
    bool frictional_;
    Phase phase_ = Phase::load;
    double direction_ = -1.0;     // dλ sign of the phase
    double min_stretch_ = 1.0;    // smallest λ reached before this phase
    double stop_pressure_ = 0.0;
    std::vector<contact::NormalHistory> history_;  // at the phase start
    std::vector<double> noise_floor_;              // per cohort: forces below it are integration noise
    std::vector<TangentialMode> mode_;
    // The orientation nodes at the stretch of the sweep in progress (bed, tangential_forces): scratch,
    // so that the right-hand side allocates nothing after its first call.
    mutable std::vector<OrientationPoint> orientations_;
    // The orientation nodes just past the stretch of the last update_modes (begin_phase reads them too).
    std::vector<OrientationPoint> ahead_;
};

// > 0 when sticking is admissible for a cohort sliding in direction `sign` (DESIGN 1.6: stick needs
// tan θ ≤ μ kn/kt on loading). Derived per unit forward step: the stick rate of T is −kt du, the
// limit's rate σ μ kn dδ; sticking keeps T inside the cone iff μ kn dδ + σ kt du > 0. Divided by
// kt (T form) or written for ξ = T/kt (unloading, limit μ (E*/4G*)(δ − δp)), so it stays finite
// at onset where kn = kt = 0. `Real`: double, or Lanes for one cohort per lane.
template <class Real>
[[gnu::always_inline]] inline Real restick_margin(const Real& friction, const Real& limit_per_stiffness,
                                                  const Real& elastic_stiffness_ratio, bool unloading,
                                                  double direction, const BasicCohortPoint<Real>& p,
                                                  const Real& sign) {
    const Real overlap_forward = p.overlap_rate * direction, slip_forward = p.slip_rate * direction;
    Real ratio = limit_per_stiffness;
    if (!unloading) {
        if constexpr (std::is_same_v<Real, double>)
            ratio = p.tangential_stiffness > 0.0 ? p.normal.stiffness / p.tangential_stiffness : elastic_stiffness_ratio;
        else
            ratio = select(p.tangential_stiffness > 0.0, p.normal.stiffness / p.tangential_stiffness,
                           elastic_stiffness_ratio);
    }
    return friction * ratio * overlap_forward + sign * slip_forward;
}

// Inline: settle() asks it of every sliding cohort at every node (8 % of the main job's curve out of line).
inline double CompactionProblem::restick_margin(std::size_t k, const CohortPoint& p, double sign) const {
    const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
    return medium::restick_margin(pair.law.tangential.friction, pair.limit_per_stiffness, pair.elastic_stiffness_ratio,
                                  unloading_form(phase_), direction_, p, sign);
}

}  // namespace granpress::medium
