#include "granpress/medium/cohort_paths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/medium/event_crossing.hpp"
#include "granpress/medium/kinematics.hpp"

namespace granpress::medium {
namespace {

constexpr double none = std::numeric_limits<double>::quiet_NaN();

double sign_of(TangentialMode m) { return m == TangentialMode::slip_backward ? -1.0 : 1.0; }

}  // namespace

CohortPaths::CohortPaths(const MediumModel& model, CompactionProblem& problem)
    : model_(model), problem_(problem), frictional_(problem.frictional()) {
    const std::size_t n = model.cohorts.size();
    geometry_.reserve(n);
    terms_.reserve(n);
    for (const Cohort& c : model.cohorts) {
        const PairType& pair = model.pairs[static_cast<std::size_t>(c.pair)];
        geometry_.push_back(cohort_geometry(pair.contact_distance, c.initial_distance, c.orientation_cosine));
        const double mu = pair.law.tangential.friction;
        terms_.push_back({&pair, &c, mu, mu * pair.limit_per_stiffness, 0.0, {}});
    }
    state_.resize(n);
    start_.resize(n);
    cap_.assign(n, none);
    contact_end_.assign(n, none);
    apart_.assign(n, -std::numeric_limits<double>::infinity());
    first_checkpoint_.assign(n, 0);
    checkpoint_count_.assign(n, 0);
    full_.assign(static_cast<std::size_t>(problem.size()), 0.0);
    orientations_.resize(model.orientation_cosines.size());
    node_points_.resize(model.orientation_cosines.size());
    previous_points_.resize(model.orientation_cosines.size());
    // Events in one scan interval are few (a cohort switches at most a few times in it): room for
    // two per cohort keeps advance() allocation-free.
    checkpoints_.reserve(2 * n + 16);
    breakpoints_ahead_.reserve(4);
}

// Inlined into the per-node loops, so that consecutive cohorts' square roots overlap (as in the
// algebraic oracle's loop); called out of line it costs twice as much per cohort.
[[gnu::always_inline]] inline CohortPoint CohortPaths::evaluate(std::size_t k, double stretch) const {
    return evaluate_cohort_in_phase(*terms_[k].pair, *terms_[k].cohort, problem_.history(k), stretch, geometry_[k].sine);
}

bool CohortPaths::in_contact(std::size_t k, const CohortPoint& p) const { return p.overlap > terms_[k].touching; }

double CohortPaths::loading_increment(std::size_t k, const State& from, double to, double overlap_to) const {
    const CohortGeometry& g = geometry_[k];
    const PairType& pair = *terms_[k].pair;
    const contact::ContactLaw& law = pair.law;
    const double overlap_from = std::isnan(from.overlap) ? cohort_overlap(g, from.stretch) : from.overlap;
    return loading_stick_increment(g, law.normal, pair.cap_branch, problem_.history(k), terms_[k].roots,
                                   law.tangential.stiffness_per_radius, overlap_from, overlap_to,
                                   stick_panels(to - from.stretch), evaluations_);
}

// s(λ, c) of cohort k: the orientation point's when λ is a node the sweep keeps (the same doubles),
// else its root. Unloading increments mostly run from node to node.
double CohortPaths::stretch_factor_at(std::size_t k, double stretch) const {
    const std::size_t j = static_cast<std::size_t>(terms_[k].cohort->orientation);
    if (stretch == node_points_stretch_) return node_points_[j].factor;
    if (stretch == previous_points_stretch_) return previous_points_[j].factor;
    return stretch_factor(stretch, geometry_[k].cosine);
}

double CohortPaths::unloading_decrement(std::size_t k, double from, double to) const {
    return tangential_displacement_change(geometry_[k], from, stretch_factor_at(k, from), to, stretch_factor_at(k, to));
}

double CohortPaths::stick_value(std::size_t k, const State& s, double stretch, double overlap) const {
    if (stretch == s.stretch) return s.value;
    return direction_ < 0.0 ? s.value + loading_increment(k, s, stretch, overlap)
                            : s.value - unloading_decrement(k, s.stretch, stretch);
}

double CohortPaths::tangential_force(std::size_t k, const State& s, double stretch, const CohortPoint& p) const {
    if (!frictional_ || !in_contact(k, p)) return 0.0;  // T = 0 out of contact whatever the mode
    if (s.mode != TangentialMode::stick) return sign_of(s.mode) * terms_[k].friction * p.normal.force;
    const double value = stick_value(k, s, stretch, p.overlap);
    return direction_ < 0.0 ? value : p.tangential_stiffness * value;
}

const CohortPaths::State& CohortPaths::state_at(std::size_t k, double stretch) const {
    const State* s = &start_[k];
    const std::size_t first = first_checkpoint_[k], end = first + checkpoint_count_[k];
    for (std::size_t i = first; i < end && direction_ * (stretch - checkpoints_[i].stretch) >= 0.0; ++i)
        s = &checkpoints_[i];
    return *s;
}

void CohortPaths::begin_phase(double stretch, const double* y) {
    direction_ = problem_.direction();
    min_stretch_ = problem_.min_stretch();
    node_ = stretch;
    checkpoints_.clear();
    std::copy(y, y + full_.size(), full_.begin());
    // The phase start is the first node of its sweep (advance() takes the start of its first increment here).
    orientation_points(model_, stretch, node_points_);
    node_points_stretch_ = stretch;
    for (std::size_t k = 0; k < state_.size(); ++k) {
        const Cohort& c = *terms_[k].cohort;
        const CohortPoint here = evaluate_cohort_in_phase(*terms_[k].pair, c, problem_.history(k), node_points_[c.orientation]);
        state_[k] = {stretch, frictional_ ? y[1 + k] : 0.0, problem_.mode(k), here.overlap};
        start_[k] = state_[k];
        first_checkpoint_[k] = 0;
        checkpoint_count_[k] = 0;
        cap_[k] = contact_end_[k] = none;
        const PairType& pair = *terms_[k].pair;
        terms_[k].touching = contact::touching_overlap(pair.law.normal, problem_.history(k));
        terms_[k].roots = branch_roots(pair.law.normal, pair.cap_branch, problem_.history(k));
        const CohortGeometry& g = geometry_[k];
        const double l = stretch_at_overlap(g.contact_distance, g.initial_distance, g.cosine, terms_[k].touching);
        const bool contact = in_contact(k, here);
        const double infinity = std::numeric_limits<double>::infinity();
        if (direction_ < 0.0) apart_[k] = contact ? infinity : std::isfinite(l) ? l : -infinity;
        else apart_[k] = !contact ? -infinity : std::isfinite(l) ? l : infinity;
        if (!frictional_) continue;
        breakpoints_ahead_.clear();
        problem_.cohort_breakpoints(k, stretch, 0.0, breakpoints_ahead_);  // the cap: the problem's own stop
        if (!breakpoints_ahead_.empty()) cap_[k] = breakpoints_ahead_.front();
        // Loading: first touch (events start there); unloading: contact loss (events end there).
        if (std::isfinite(l) && contact == (direction_ > 0.0) && direction_ * (l - stretch) > 0.0) contact_end_[k] = l;
    }
}

bool CohortPaths::find_event(std::size_t k, double end, const CohortPoint& at_end, Event& event, double& value_at_end) {
    const State s = state_[k];
    const Terms& q = terms_[k];
    // Events start at first touch if that is still ahead (before it T = μFn = 0).
    const double onset = contact_end_[k];
    const double left = direction_ < 0.0 && std::isfinite(onset) && onset < s.stretch ? onset : s.stretch;
    if (s.mode != TangentialMode::stick) {
        // Re-stick: the stick rate falls back inside the cone (also just past the cap).
        const double sign = sign_of(s.mode);
        const double margin = problem_.restick_margin(k, at_end, sign);
        if (!(margin > 0.0)) return false;
        auto g = [&](double l) { return problem_.restick_margin(k, evaluate(k, l), sign); };
        event = {first_crossing(g, left, end, margin), true, false, 0.0};
        return true;
    }
    // Stick: |T| reaches μFn (loading, T form), or |ξ| reaches μ (E*/4G*)(δ − δp) (unloading, ξ form).
    auto limit = [&](const CohortPoint& p) {
        return direction_ < 0.0 ? q.friction * p.normal.force : q.limit_per_overlap * (p.overlap - q.touching);
    };
    // Their slopes in λ: the stick rates dT = −kt du, dξ = −du (DESIGN 1.4), and dFn = kn dδ.
    auto stick_rate = [&](const CohortPoint& p) {
        return direction_ < 0.0 ? -p.tangential_stiffness * p.slip_rate : -p.slip_rate;
    };
    auto limit_rate = [&](const CohortPoint& p) {
        return direction_ < 0.0 ? q.friction * p.normal.stiffness * p.overlap_rate : q.limit_per_overlap * p.overlap_rate;
    };
    const double value = stick_value(k, s, end, at_end.overlap), bound = limit(at_end);
    value_at_end = value;
    double best = none;
    bool forward = false;
    for (const double side : {1.0, -1.0}) {
        const double g_end = side * value - bound;
        if (!(g_end > 0.0)) continue;
        auto g = [&](double l) {
            const CohortPoint p = evaluate(k, l);
            return std::pair{side * stick_value(k, s, l, p.overlap) - limit(p), side * stick_rate(p) - limit_rate(p)};
        };
        const double root =
            first_crossing_newton(g, left, end, g_end, side * stick_rate(at_end) - limit_rate(at_end));
        if (std::isnan(best) || direction_ * (root - best) < 0.0) {
            best = root;
            forward = side > 0.0;
        }
    }
    if (std::isnan(best)) return false;
    event = {best, forward, !forward, stick_value(k, s, best)};
    return true;
}

void CohortPaths::record(std::size_t k) {
    checkpoints_.push_back(state_[k]);
    ++checkpoint_count_[k];
}

void CohortPaths::advance_segment(std::size_t k, double end, const CohortPoint& at_end) {
    State& s = state_[k];
    if (!frictional_) {
        s.stretch = end;
        s.overlap = at_end.overlap;
        return;
    }
    int events_here = 0;
    double last = none;
    while (s.stretch != end) {
        double stop = end;
        CohortPoint at_stop = at_end;
        if (!in_contact(k, at_end)) {
            // Loading: not touching yet (T = 0 until first touch). Unloading: the contact opens on
            // the way, at the closed-form stretch where δ falls to δp; events only up to there.
            const double loss = contact_end_[k];
            if (direction_ < 0.0 || !std::isfinite(loss) || !(loss > s.stretch)) {
                if (s.mode == TangentialMode::stick) s.value = stick_value(k, s, end, at_end.overlap);
                s.stretch = end;
                s.overlap = at_end.overlap;
                return;
            }
            stop = std::min(loss, end);
            at_stop = evaluate(k, stop);
        }
        Event e;
        double value = s.value;
        if (!find_event(k, stop, at_stop, e, value)) {
            if (s.mode == TangentialMode::stick) s.value = stop == end ? value : stick_value(k, s, end, at_end.overlap);
            s.stretch = end;
            s.overlap = at_end.overlap;
            return;
        }
        ++events_;
        events_here = std::abs(e.stretch - last) < 1e-13 ? events_here + 1 : 0;
        last = e.stretch;
        if (events_here > 32)
            throw NumericalError(fmt::format("event chattering at stretch {:.15g} (cohort {}, cos θ0 = {:.4f}): the "
                                             "stick/slip modes do not settle", e.stretch, k, geometry_[k].cosine));
        full_[1 + k] = e.value;
        problem_.apply_event(k, e.forward ? 1 : 0, e.backward ? 1 : 0, e.stretch, full_.data());
        s = {e.stretch, full_[1 + k], problem_.mode(k)};
        record(k);
    }
}

void CohortPaths::advance_cohort(std::size_t k, double to, const CohortPoint& at_to) {
    State& s = state_[k];
    for (;;) {
        const double cap = cap_[k];
        const bool cap_here = std::isfinite(cap) && direction_ * (cap - s.stretch) > 0.0 && direction_ * (cap - to) <= 0.0;
        if (!cap_here) {
            advance_segment(k, to, at_to);
            return;
        }
        // The cap: kn jumps by √(δe/δy), so a sliding cohort may re-stick here without load reversal.
        advance_segment(k, cap, cap == to ? at_to : evaluate(k, cap));
        cap_[k] = none;
        ++breakpoints_;
        full_[1 + k] = s.value;
        if (problem_.update_mode(k, cap, full_.data())) {
            s = {cap, full_[1 + k], problem_.mode(k)};
            record(k);
        }
    }
}

// Inlined into advance() for the same reason as evaluate(): consecutive cohorts' stick quadratures
// and re-stick margins then overlap (k0 curve 1.37-1.40 -> 1.30-1.32 ms in alternating pinned runs).
[[gnu::always_inline]] inline bool CohortPaths::settle(std::size_t k, double to, const CohortPoint& at_to, double& tangential) {
    State& s = state_[k];
    const double cap = cap_[k];
    if (std::isfinite(cap) && direction_ * (cap - s.stretch) > 0.0 && direction_ * (cap - to) <= 0.0) return false;
    const Terms& q = terms_[k];
    tangential = 0.0;
    if (!(at_to.overlap > q.touching)) {
        // Not touching yet (loading), or apart since an earlier interval (unloading): T = 0.
        const double loss = contact_end_[k];
        if (direction_ > 0.0 && std::isfinite(loss) && loss > s.stretch) return false;
        if (s.mode == TangentialMode::stick) s.value = stick_value(k, s, to, at_to.overlap);
        s.stretch = to;
        s.overlap = at_to.overlap;
        return true;
    }
    // The event functions are monotone or unimodal between caps: no sign change at `to`, no event.
    if (s.mode != TangentialMode::stick) {
        const double sign = sign_of(s.mode);
        if (problem_.restick_margin(k, at_to, sign) > 0.0) return false;
        s.stretch = to;
        s.overlap = at_to.overlap;
        tangential = sign * q.friction * at_to.normal.force;
        return true;
    }
    const double value = stick_value(k, s, to, at_to.overlap);
    const double limit = direction_ < 0.0 ? q.friction * at_to.normal.force : q.limit_per_overlap * (at_to.overlap - q.touching);
    if (value > limit || value < -limit) return false;
    s.value = value;
    s.stretch = to;
    s.overlap = at_to.overlap;
    tangential = direction_ < 0.0 ? value : at_to.tangential_stiffness * value;
    return true;
}

BedSample CohortPaths::finish(BedSample sample, double active, double stretch) const {
    finish_bed(sample.stress, model_, model_.settings.initial_density / stretch);
    sample.sliding = active > 0.0 ? sample.sliding / active : 0.0;
    return sample;
}

BedSample CohortPaths::advance(double stretch) {
    BedSample out;
    double active = 0.0;
    checkpoints_.clear();
    const double min_stretch = std::min(min_stretch_, stretch);
    std::swap(node_points_, previous_points_);
    previous_points_stretch_ = node_points_stretch_;
    orientation_points(model_, stretch, node_points_);
    node_points_stretch_ = stretch;
    node_ = stretch;
    // Without friction a cohort has no state along the interval: the bed at the node is all there is.
    if (!frictional_) return bed_from(stretch, node_points_, advances_);
    for (std::size_t k = 0; k < state_.size(); ++k) {
        start_[k] = state_[k];
        first_checkpoint_[k] = static_cast<std::uint32_t>(checkpoints_.size());
        checkpoint_count_[k] = 0;
        const Cohort& c = model_.cohorts[k];
        if (!ever_touched(c, min_stretch)) {  // not touching anywhere in the interval: T = 0
            state_[k].stretch = stretch;
            state_[k].overlap = none;
            continue;
        }
        if (apart(k, std::min(stretch, state_[k].stretch))) {  // apart through the whole interval
            state_[k].stretch = stretch;
            state_[k].overlap = none;
            out.stress.coordination += c.weight;
            out.stress.fraction_separated += c.weight;
            continue;
        }
        const CohortPoint p = evaluate_cohort_in_phase(*terms_[k].pair, c, problem_.history(k), node_points_[c.orientation]);
        ++advances_;
        double t = 0.0;
        if (!settle(k, stretch, p, t)) {
            advance_cohort(k, stretch, p);
            t = tangential_force(k, state_[k], stretch, p);
        }
        add_cohort(out.stress, c, p, t);
        if (p.normal.force > 0.0) {
            active += c.weight;
            if (state_[k].mode != TangentialMode::stick) out.sliding += c.weight;
        }
    }
    return finish(out, active, stretch);
}

BedSample CohortPaths::bed_at(double stretch) const {
    orientation_points(model_, stretch, orientations_);
    long evaluated = 0;
    return bed_from(stretch, orientations_, evaluated);
}

BedSample CohortPaths::bed_from(double stretch, const std::vector<OrientationPoint>& points, long& evaluated) const {
    BedSample out;
    double active = 0.0;
    const double min_stretch = std::min(min_stretch_, stretch);
    long count = 0;
    for (std::size_t k = 0; k < state_.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        if (!ever_touched(c, min_stretch)) continue;
        if (apart(k, stretch)) {
            out.stress.coordination += c.weight;
            out.stress.fraction_separated += c.weight;
            continue;
        }
        const CohortPoint p = evaluate_cohort_in_phase(*terms_[k].pair, c, problem_.history(k), points[c.orientation]);
        ++count;
        const State& s = state_at(k, stretch);
        add_cohort(out.stress, c, p, tangential_force(k, s, stretch, p));
        if (p.normal.force > 0.0) {
            active += c.weight;
            if (frictional_ && s.mode != TangentialMode::stick) out.sliding += c.weight;
        }
    }
    evaluated += count;
    return finish(out, active, stretch);
}

void CohortPaths::write_state(double stretch, double* y) {
    if (!frictional_) return;
    for (std::size_t k = 0; k < state_.size(); ++k) {
        const State s = stretch == node_ ? state_[k] : state_at(k, stretch);
        y[1 + k] = s.mode == TangentialMode::stick ? stick_value(k, s, stretch) : s.value;
        problem_.set_mode(k, s.mode);
    }
}

void CohortPaths::add_stats(SolverStats& stats) const {
    stats.steps += advances_;
    stats.rhs_evaluations += evaluations_;
    stats.events += events_;
    stats.breakpoints += breakpoints_;
}

}  // namespace granpress::medium
