#pragma once
// Every cohort's tangential force along one phase, cohort-wise and without a time-stepping
// integrator (DESIGN 1.6: under strain control the cohorts are independent; only the stop condition
// couples them). Each cohort's normal state is closed form in λ, its stick solution is closed form
// (unloading) or a rounding-exact quadrature (loading, stick_integral.hpp), its slip solution is
// algebraic (T = ±μFn). Events — slip onset, re-stick, the cap stop — are roots of these closed-form
// functions, located per cohort; the mode decided at each event, breakpoint and phase start is
// CompactionProblem's own, so this path and the integrators make the same decisions.
// The state is kept in CompactionProblem's variables (T on loading, ξ = T/kt on unloading).
// The sweeps take the cohorts in packs of lane_count (core/lanes.hpp), laid out by pair type, so that
// a pack shares its laws: the common case (no cap, no event, no first touch or contact loss in the
// interval) runs in lanes, lane by lane the scalar path's doubles; a lane that needs more takes the
// scalar path, which decides every event as before. Only the order of the bed's sums differs.
#include <cstdint>
#include <limits>
#include <vector>

#include "granpress/core/lanes.hpp"
#include "granpress/medium/bed_state.hpp"
#include "granpress/medium/compaction_problem.hpp"
#include "granpress/medium/stick_integral.hpp"

namespace granpress::medium {

// The bed at one stretch as the output needs it: stresses and the share of sliding contacts.
struct BedSample {
    BedStress stress;
    double sliding = 0.0;
};

class CohortPaths {
public:
    CohortPaths(const MediumModel& model, CompactionProblem& problem);

    // After problem.begin_phase(phase, stretch, y): takes its modes, states and phase histories.
    void begin_phase(double stretch, const double* y);
    // Advances every cohort to `stretch` (the next scan node) and returns the bed there. The events
    // on the way are kept until the next call: bed_at() then evaluates the bed anywhere in between.
    BedSample advance(double stretch);
    // The bed at a stretch inside the interval last advanced (or at the phase start).
    BedSample bed_at(double stretch) const;
    // The state at a stretch inside that interval into y (CompactionProblem's form) and the problem's
    // modes: the phase ends there.
    void write_state(double stretch, double* y);

    void add_stats(SolverStats& stats) const;

private:
    struct State {
        double stretch = 1.0;
        double value = 0.0;  // T (loading) or ξ (unloading) while sticking; unused while sliding
        TangentialMode mode = TangentialMode::slip_forward;
        // δ at `stretch` where the sweep had it at hand (NaN: not kept): the start of the next loading
        // stick increment, which would otherwise take a root and a division to find it again.
        double overlap = std::numeric_limits<double>::quiet_NaN();
    };
    // The states of every slot at one stretch, in lane arrays (the mode as its value in a double).
    struct States {
        LaneArray stretch, value, mode, overlap;
    };
    struct Event {
        double stretch;
        bool forward;  // which limit (slip onset) or re-stick
        bool backward;
        double value;  // the state there
    };

    // What the scalar path reads of a cohort, in one place.
    struct Terms {
        const PairType* pair;
        const Cohort* cohort;
        double friction;           // μ
        double limit_per_overlap;  // μ E*/(4G*): the ξ-form limit per δ − δp (unloading)
        double touching = 0.0;     // δp of the phase's history (0: never yielded)
        BranchRoots roots;         // of the phase's history: the loading quadrature's constant factors
    };
    // A pair type's laws in lanes: the cohorts are laid out in packs of one pair type each.
    struct PairLanes {
        contact::BasicNormalLaw<Lanes> law;
        contact::BasicUnloadingBranch<Lanes> cap;
        contact::BasicTangentialLaw<Lanes> tangential;
        Lanes contact_distance, limit_per_overlap, limit_per_stiffness, elastic_stiffness_ratio, plastic_root, cap_root;
    };
    // One pack's cohorts as lanes, at the phase's history.
    struct Pack {
        std::size_t first;  // its first slot
        const PairLanes* pair;
        Lanes distance, cosine, sine, weight;
        contact::BasicNormalHistory<Lanes> history;
    };

    // The scalar path: one cohort k, through its own state `s`, for the events, caps and first touches
    // that the lanes leave to it.
    CohortPoint evaluate(std::size_t k, double stretch) const;
    double stretch_factor_at(std::size_t k, double stretch) const;
    // The scalar path's common case: no cap ahead and no event by `to`. False: take advance_cohort().
    bool settle(std::size_t k, State& s, double to, const CohortPoint& at_to, double& tangential);
    bool in_contact(std::size_t k, const CohortPoint& p) const;
    double loading_increment(std::size_t k, const State& from, double to, double overlap_to) const;
    double unloading_decrement(std::size_t k, double from, double to) const;
    // The stick state from `s` at `stretch` (no event in between), where the overlap is `overlap`.
    double stick_value(std::size_t k, const State& s, double stretch, double overlap) const;
    double stick_value(std::size_t k, const State& s, double stretch) const {
        return stick_value(k, s, stretch, cohort_overlap(geometry_[k], stretch));
    }
    double tangential_force(std::size_t k, const State& s, double stretch, const CohortPoint& p) const;
    State state_of(const States& states, std::size_t k) const;
    void put(States& states, std::size_t k, const State& s);
    State state_at(std::size_t k, double stretch) const;
    void advance_cohort(std::size_t k, State& s, double to, const CohortPoint& at_to);
    void advance_segment(std::size_t k, State& s, double end, const CohortPoint& at_end);
    bool find_event(std::size_t k, const State& s, double end, const CohortPoint& at_end, Event& event,
                    double& value_at_end);
    void record(std::size_t k, const State& s);

    // The lanes: a pack of cohorts at once, lane by lane the scalar path's doubles.
    Pack pack(std::size_t index) const;
    BasicCohortPoint<Lanes> pack_point(const Pack& pk, const std::vector<OrientationPoint>& points,
                                       BasicOrientationPoint<Lanes>& at) const;
    // stick_value of each lane from the state (from, value, from_overlap) to `to`, where the point is
    // `p` and s(λ, c) is `factor_to`; lanes the lanes cannot take (a different panel count) join `general`.
    Lanes stick_values(const Pack& pk, const Lanes& from, const Lanes& value, const Lanes& from_overlap, double to,
                       const BasicCohortPoint<Lanes>& p, const Lanes& factor_to, LaneMask& general) const;
    BedSample finish(BedSample sample, double active, double stretch) const;
    // The bed at `stretch`, a stretch of the interval last advanced, from the orientation nodes there;
    // counts the cohorts it evaluates into `evaluated`.
    BedSample bed_from(double stretch, const std::vector<OrientationPoint>& points, long& evaluated) const;
    bool apart(std::size_t k, double stretch) const { return stretch > apart_[slot_[k]] + 1e-12; }
    // Reorders the slots of each pair type's packs by `order` (a permutation of all slots that keeps
    // every pack's pair type): every per-slot array below moves with them.
    void permute_slots(const std::vector<std::uint32_t>& order);

    const MediumModel& model_;
    CompactionProblem& problem_;
    bool frictional_;
    std::vector<CohortGeometry> geometry_;
    std::vector<Terms> terms_;
    double direction_ = -1.0;
    double min_stretch_ = 1.0;  // as CompactionProblem's: the smallest λ before this phase
    double node_ = 1.0;         // the end of the interval last advanced

    // The lanes' layout: each pair type's cohorts in model order (on unloading, in the order they come
    // apart, so that the packs still in contact stay full), padded to whole packs by slots that never
    // touch. Every per-slot array is listed in permute_slots().
    std::vector<std::uint32_t> slot_;     // of each cohort
    std::vector<std::int32_t> cohort_;    // of each slot (−1: padding)
    std::vector<std::uint32_t> pack_pair_;
    std::vector<std::int32_t> orientation_;  // of each slot: its node in the orientation points
    std::vector<PairLanes> pair_lanes_;
    // Per slot, fixed: r, c, b, weight, λ at first touch, and tan θ(δ)'s constants (CohortGeometry).
    LaneArray distance_, cosine_, sine_, weight_, touch_stretch_, inverse_distance_, inverse_cosine2_,
        initial_tangent_;
    // Per slot, of the phase: the history (δm, Rp, δp) and √Rp.
    LaneArray max_overlap_, branch_radius_, branch_plastic_, reloading_root_;
    LaneArray cap_;          // the cap stop still ahead in this phase (NaN: none)
    LaneArray contact_end_;  // onset (loading) or contact loss (unloading) in this phase (NaN: none)
    // Out of contact for λ above this (before first touch on loading, after contact loss on unloading):
    // such a cohort adds only its weight to the bed (Z and the separated share), without evaluation.
    LaneArray apart_;
    States state_;  // at the end of the interval last advanced
    States start_;  // at its start (the two swap at every node)
    // Checkpoints of the interval, grouped by cohort: after every event and every mode update.
    std::vector<State> checkpoints_;
    std::vector<std::uint32_t> first_checkpoint_, checkpoint_count_;
    std::vector<std::uint32_t> checkpointed_;  // the cohorts with checkpoints in the interval
    LaneArray has_checkpoints_;                // per slot: 1 for those
    std::vector<std::uint32_t> order_;          // permute_slots' scratch
    LaneArray permuted_;
    std::vector<std::int32_t> permuted_index_;
    std::vector<double> full_;  // a full-length problem state for the problem's per-cohort decisions
    std::vector<double> breakpoints_ahead_;
    // The orientation nodes at the stretch of the sweep in progress (bed_at): scratch.
    mutable std::vector<OrientationPoint> orientations_;
    // The orientation nodes of the last two nodes swept (advance, begin_phase), and the stretches they
    // are at (NaN: none yet): the scalar path's unloading increments between them take s(λ, c) from here.
    std::vector<OrientationPoint> node_points_, previous_points_;
    double node_points_stretch_ = std::numeric_limits<double>::quiet_NaN();
    double previous_points_stretch_ = std::numeric_limits<double>::quiet_NaN();
    long advances_ = 0, events_ = 0, breakpoints_ = 0;
    mutable long evaluations_ = 0;
};

}  // namespace granpress::medium
