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
    // Slots: each pair type's cohorts in model order, then padding to a whole pack.
    slot_.assign(n, 0);
    for (std::size_t p = 0; p < model.pairs.size(); ++p) {
        const PairType& pair = model.pairs[p];
        const contact::NormalLaw& law = pair.law.normal;
        pair_lanes_.push_back({{Lanes(law.effective_modulus), Lanes(law.effective_radius), Lanes(law.hertz_coefficient),
                                Lanes(law.yield_overlap), Lanes(law.yield_force), Lanes(law.plastic_stiffness),
                                Lanes(law.max_plastic_overlap)},
                               {Lanes(pair.cap_branch.unloading_radius), Lanes(pair.cap_branch.plastic_overlap)},
                               {Lanes(pair.law.tangential.stiffness_per_radius), Lanes(pair.law.tangential.friction)},
                               Lanes(pair.contact_distance),
                               Lanes(pair.law.tangential.friction * pair.limit_per_stiffness),
                               Lanes(pair.limit_per_stiffness),
                               Lanes(pair.elastic_stiffness_ratio),
                               Lanes(std::sqrt(law.effective_radius)),
                               Lanes(std::sqrt(pair.cap_branch.unloading_radius))});
        for (std::size_t k = 0; k < n; ++k) {
            if (static_cast<std::size_t>(model.cohorts[k].pair) != p) continue;
            if (cohort_.size() % lane_count == 0) pack_pair_.push_back(static_cast<std::uint32_t>(p));
            slot_[k] = static_cast<std::uint32_t>(cohort_.size());
            cohort_.push_back(static_cast<std::int32_t>(k));
        }
        while (cohort_.size() % lane_count != 0) cohort_.push_back(-1);
    }
    const std::size_t slots = cohort_.size();
    // Padding: a pair that never touches (λ at first touch NaN), of weight 0, apart from the start.
    for (LaneArray* a : {&distance_, &cosine_, &sine_, &inverse_distance_, &inverse_cosine2_, &initial_tangent_})
        a->assign(slots, 1.0);
    weight_.assign(slots, 0.0);
    orientation_.assign(slots, 0);
    touch_stretch_.assign(slots, none);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = slot_[k];
        const CohortGeometry& g = geometry_[k];
        distance_[i] = g.initial_distance;
        cosine_[i] = g.cosine;
        sine_[i] = g.sine;
        inverse_distance_[i] = g.inverse_distance;
        inverse_cosine2_[i] = g.inverse_cosine2;
        initial_tangent_[i] = g.initial_tangent;
        weight_[i] = model.cohorts[k].weight;
        orientation_[i] = model.cohorts[k].orientation;
        touch_stretch_[i] = model.cohorts[k].touch_stretch;
    }
    for (LaneArray* a : {&max_overlap_, &branch_radius_, &branch_plastic_, &reloading_root_}) a->assign(slots, 0.0);
    cap_.assign(slots, none);
    contact_end_.assign(slots, none);
    apart_.assign(slots, -std::numeric_limits<double>::infinity());
    has_checkpoints_.assign(slots, 0.0);
    for (States* states : {&state_, &start_})
        for (LaneArray* a : {&states->stretch, &states->value, &states->mode, &states->overlap}) a->assign(slots, 0.0);
    first_checkpoint_.assign(n, 0);
    checkpoint_count_.assign(n, 0);
    checkpointed_.reserve(n);
    full_.assign(static_cast<std::size_t>(problem.size()), 0.0);
    orientations_.resize(model.orientation_cosines.size());
    node_points_.resize(model.orientation_cosines.size());
    previous_points_.resize(model.orientation_cosines.size());
    // Events in one scan interval are few (a cohort switches at most a few times in it): room for
    // two per cohort keeps advance() allocation-free.
    checkpoints_.reserve(2 * n + 16);
    order_.resize(slots);
    permuted_.resize(slots);
    permuted_index_.resize(slots);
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

CohortPaths::State CohortPaths::state_of(const States& states, std::size_t k) const {
    const std::size_t i = slot_[k];
    return {states.stretch[i], states.value[i], static_cast<TangentialMode>(static_cast<int>(states.mode[i])),
            states.overlap[i]};
}

void CohortPaths::put(States& states, std::size_t k, const State& s) {
    const std::size_t i = slot_[k];
    states.stretch[i] = s.stretch;
    states.value[i] = s.value;
    states.mode[i] = static_cast<double>(static_cast<int>(s.mode));
    states.overlap[i] = s.overlap;
}

CohortPaths::State CohortPaths::state_at(std::size_t k, double stretch) const {
    State s = state_of(start_, k);
    const std::size_t first = first_checkpoint_[k], end = first + checkpoint_count_[k];
    for (std::size_t i = first; i < end && direction_ * (stretch - checkpoints_[i].stretch) >= 0.0; ++i)
        s = checkpoints_[i];
    return s;
}

void CohortPaths::begin_phase(double stretch, const double* y) {
    direction_ = problem_.direction();
    min_stretch_ = problem_.min_stretch();
    node_ = stretch;
    checkpoints_.clear();
    for (const std::uint32_t k : checkpointed_) checkpoint_count_[k] = 0;
    checkpointed_.clear();
    std::fill(has_checkpoints_.begin(), has_checkpoints_.end(), 0.0);
    std::copy(y, y + full_.size(), full_.begin());
    // The phase start is the first node of its sweep (advance() takes the start of its first increment here).
    orientation_points(model_, stretch, node_points_);
    node_points_stretch_ = stretch;
    for (std::size_t i = 0; i < cohort_.size(); ++i) {  // padding: at the phase start, never touching
        if (cohort_[i] >= 0) continue;
        state_.stretch[i] = stretch;
        state_.overlap[i] = none;
    }
    for (std::size_t k = 0; k < terms_.size(); ++k) {
        const Cohort& c = *terms_[k].cohort;
        const contact::NormalHistory& history = problem_.history(k);
        const CohortPoint here = evaluate_cohort_in_phase(*terms_[k].pair, c, history, node_points_[c.orientation]);
        put(state_, k, {stretch, frictional_ ? y[1 + k] : 0.0, problem_.mode(k), here.overlap});
        const std::size_t i = slot_[k];
        cap_[i] = contact_end_[i] = none;
        max_overlap_[i] = history.max_overlap;
        branch_radius_[i] = history.branch.unloading_radius;
        branch_plastic_[i] = history.branch.plastic_overlap;
        const PairType& pair = *terms_[k].pair;
        terms_[k].touching = contact::touching_overlap(pair.law.normal, history);
        terms_[k].roots = branch_roots(pair.law.normal, pair.cap_branch, history);
        reloading_root_[i] = terms_[k].roots.reloading;
        const CohortGeometry& g = geometry_[k];
        const double l = stretch_at_overlap(g.contact_distance, g.initial_distance, g.cosine, terms_[k].touching);
        const bool contact = in_contact(k, here);
        const double infinity = std::numeric_limits<double>::infinity();
        if (direction_ < 0.0) apart_[i] = contact ? infinity : std::isfinite(l) ? l : -infinity;
        else apart_[i] = !contact ? -infinity : std::isfinite(l) ? l : infinity;
        if (!frictional_) continue;
        breakpoints_ahead_.clear();
        problem_.cohort_breakpoints(k, stretch, 0.0, breakpoints_ahead_);  // the cap: the problem's own stop
        if (!breakpoints_ahead_.empty()) cap_[i] = breakpoints_ahead_.front();
        // Loading: first touch (events start there); unloading: contact loss (events end there).
        if (std::isfinite(l) && contact == (direction_ > 0.0) && direction_ * (l - stretch) > 0.0) contact_end_[i] = l;
    }
    if (direction_ > 0.0) {
        // Unloading: a cohort is live until it comes apart (apart_), so each pair type's slots go in
        // that order, latest first; padding (−∞) stays last. Most of an unloaded bed is apart, and a pack
        // costs the same with one live lane as with all of them.
        for (std::size_t j = 0; j < order_.size(); ++j) order_[j] = static_cast<std::uint32_t>(j);
        for (std::size_t first = 0; first < order_.size();) {
            std::size_t end = first;
            while (end < order_.size() && pack_pair_[end / lane_count] == pack_pair_[first / lane_count]) end += lane_count;
            std::stable_sort(order_.begin() + static_cast<std::ptrdiff_t>(first),
                             order_.begin() + static_cast<std::ptrdiff_t>(end),
                             [&](std::uint32_t a, std::uint32_t b) { return apart_[a] > apart_[b]; });
            first = end;
        }
        permute_slots(order_);
    }
    start_ = state_;
}

void CohortPaths::permute_slots(const std::vector<std::uint32_t>& order) {
    auto permute = [&](auto& values, auto& scratch) {
        for (std::size_t j = 0; j < order.size(); ++j) scratch[j] = values[order[j]];
        std::swap(values, scratch);
    };
    for (LaneArray* a : {&distance_, &cosine_, &sine_, &weight_, &touch_stretch_, &inverse_distance_,
                         &inverse_cosine2_, &initial_tangent_, &max_overlap_, &branch_radius_, &branch_plastic_,
                         &reloading_root_, &cap_, &contact_end_, &apart_, &has_checkpoints_, &state_.stretch,
                         &state_.value, &state_.mode, &state_.overlap})
        permute(*a, permuted_);
    permute(orientation_, permuted_index_);
    permute(cohort_, permuted_index_);
    for (std::size_t j = 0; j < cohort_.size(); ++j)
        if (cohort_[j] >= 0) slot_[static_cast<std::size_t>(cohort_[j])] = static_cast<std::uint32_t>(j);
}

bool CohortPaths::find_event(std::size_t k, const State& s, double end, const CohortPoint& at_end, Event& event,
                             double& value_at_end) {
    const Terms& q = terms_[k];
    // Events start at first touch if that is still ahead (before it T = μFn = 0).
    const double onset = contact_end_[slot_[k]];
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

void CohortPaths::record(std::size_t k, const State& s) {
    if (checkpoint_count_[k]++ == 0) {
        first_checkpoint_[k] = static_cast<std::uint32_t>(checkpoints_.size());
        checkpointed_.push_back(static_cast<std::uint32_t>(k));
        has_checkpoints_[slot_[k]] = 1.0;
    }
    checkpoints_.push_back(s);
}

void CohortPaths::advance_segment(std::size_t k, State& s, double end, const CohortPoint& at_end) {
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
            const double loss = contact_end_[slot_[k]];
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
        if (!find_event(k, s, stop, at_stop, e, value)) {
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
        record(k, s);
    }
}

void CohortPaths::advance_cohort(std::size_t k, State& s, double to, const CohortPoint& at_to) {
    double& cap = cap_[slot_[k]];
    for (;;) {
        const bool cap_here = std::isfinite(cap) && direction_ * (cap - s.stretch) > 0.0 && direction_ * (cap - to) <= 0.0;
        if (!cap_here) {
            advance_segment(k, s, to, at_to);
            return;
        }
        // The cap: kn jumps by √(δe/δy), so a sliding cohort may re-stick here without load reversal.
        const double at = cap;
        advance_segment(k, s, at, at == to ? at_to : evaluate(k, at));
        cap = none;
        ++breakpoints_;
        full_[1 + k] = s.value;
        if (problem_.update_mode(k, at, full_.data())) {
            s = {at, full_[1 + k], problem_.mode(k)};
            record(k, s);
        }
    }
}

// The scalar path's try before the general one (advance_cohort), for a cohort the lanes left to it.
bool CohortPaths::settle(std::size_t k, State& s, double to, const CohortPoint& at_to, double& tangential) {
    const double cap = cap_[slot_[k]];
    if (std::isfinite(cap) && direction_ * (cap - s.stretch) > 0.0 && direction_ * (cap - to) <= 0.0) return false;
    const Terms& q = terms_[k];
    tangential = 0.0;
    if (!(at_to.overlap > q.touching)) {
        // Not touching yet (loading), or apart since an earlier interval (unloading): T = 0.
        const double loss = contact_end_[slot_[k]];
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

CohortPaths::Pack CohortPaths::pack(std::size_t index) const {
    const std::size_t i = index * lane_count;
    return {i,
            &pair_lanes_[pack_pair_[index]],
            load_lanes(distance_, i),
            load_lanes(cosine_, i),
            load_lanes(sine_, i),
            load_lanes(weight_, i),
            {load_lanes(max_overlap_, i), {load_lanes(branch_radius_, i), load_lanes(branch_plastic_, i)}}};
}

// Each lane takes its orientation node's kinematics from `points` (orientation_points at the stretch):
// gathered, they cost less than the root and four divisions of computing them lane by lane.
[[gnu::always_inline]] inline BasicCohortPoint<Lanes> CohortPaths::pack_point(
    const Pack& pk, const std::vector<OrientationPoint>& points, BasicOrientationPoint<Lanes>& at) const {
    const OrientationPoint* node = points.data();
    const std::int32_t* j = orientation_.data() + pk.first;
    at.cosine = pk.cosine;
    at.factor = Lanes([&](auto l) { return node[j[l]].factor; });
    at.closed = Lanes([&](auto l) { return node[j[l]].closed; });
    at.factor_rate = Lanes([&](auto l) { return node[j[l]].factor_rate; });
    at.cos_theta = Lanes([&](auto l) { return node[j[l]].cos_theta; });
    at.sin_theta = Lanes([&](auto l) { return node[j[l]].sin_theta; });
    const PairLanes& q = *pk.pair;
    return detail::cohort_point<false>(q.law, q.cap, q.tangential, q.contact_distance, pk.distance, pk.history, at);
}

[[gnu::always_inline]] inline Lanes CohortPaths::stick_values(const Pack& pk, const Lanes& from, const Lanes& value,
                                                            const Lanes& from_overlap, double to,
                                                            const BasicCohortPoint<Lanes>& p, const Lanes& factor_to,
                                                            LaneMask& general) const {
    const PairLanes& q = *pk.pair;
    const std::size_t i = pk.first;
    const BasicCohortGeometry<Lanes> g{q.contact_distance,         pk.distance,
                                       pk.distance - q.contact_distance, pk.cosine,
                                       pk.sine,                    load_lanes(inverse_distance_, i),
                                       load_lanes(inverse_cosine2_, i), load_lanes(initial_tangent_, i)};
    const Lanes target(to);
    Lanes changed;
    if (direction_ < 0.0) {
        const LaneMask unknown = isnan(from_overlap);
        const Lanes overlap_from = any(unknown) ? select(unknown, cohort_overlap(g, from), from_overlap) : from_overlap;
        // Every slot's state is at the same stretch (each sweep leaves all of them at its node): one panel
        // count for the pack, stick_panels' own; a lane elsewhere would take the scalar path.
        const int panels = stick_panels(to - from[0]);
        general = general || from != Lanes(from[0]);
        const LaneBranches branches{
            select(pk.history.max_overlap > q.law.yield_overlap,
                   select(pk.history.max_overlap < q.law.max_plastic_overlap, pk.history.max_overlap,
                          Lanes(std::numeric_limits<double>::infinity())),
                   Lanes(-std::numeric_limits<double>::infinity())),
            load_lanes(reloading_root_, i),
            pk.history.branch.plastic_overlap,
            q.law.max_plastic_overlap,
            q.plastic_root,
            q.cap_root,
            q.cap.plastic_overlap};
        const Lanes increment = loading_stick_increment(
            g, branches, q.tangential.stiffness_per_radius, overlap_from, p.overlap, panels, evaluations_,
            [&](std::size_t l) {
                const std::int32_t k = cohort_[i + l];
                if (k < 0) return 0.0;
                const State s{from[l], value[l], TangentialMode::stick, overlap_from[l]};
                return loading_increment(static_cast<std::size_t>(k), s, to, p.overlap[l]);
            });
        changed = value + increment;
    } else {
        changed = value - tangential_displacement_change(g, from, stretch_factor(from, pk.cosine), target, factor_to);
    }
    return select(from == target, value, changed);
}

BedSample CohortPaths::finish(BedSample sample, double active, double stretch) const {
    finish_bed(sample.stress, model_, model_.settings.initial_density / stretch);
    sample.sliding = active > 0.0 ? sample.sliding / active : 0.0;
    return sample;
}

namespace {

// A sweep's sums: lane by lane over the packs, then across the lanes and with the scalar path's.
struct Sums {
    BasicBedStress<Lanes> lanes;
    Lanes active = 0.0, sliding = 0.0;
    BedSample scalar;
    double scalar_active = 0.0;

    void add_scalar(const Cohort& c, const CohortPoint& p, double tangential, bool sliding_mode) {
        add_cohort(scalar.stress, c, p, tangential);
        if (p.normal.force > 0.0) {
            scalar_active += c.weight;
            if (sliding_mode) scalar.sliding += c.weight;
        }
    }
    // The sample and the active weight.
    std::pair<BedSample, double> total() const {
        BedSample out = scalar;
        BedStress& b = out.stress;
        b.axial += reduce(lanes.axial);
        b.radial += reduce(lanes.radial);
        b.coordination += reduce(lanes.coordination);
        b.fraction_elastic += reduce(lanes.fraction_elastic);
        b.fraction_plastic += reduce(lanes.fraction_plastic);
        b.fraction_unloading += reduce(lanes.fraction_unloading);
        b.fraction_capped += reduce(lanes.fraction_capped);
        b.fraction_separated += reduce(lanes.fraction_separated);
        out.sliding += reduce(sliding);
        return {out, scalar_active + reduce(active)};
    }
};

Lanes sign_of(const Lanes& mode) {
    return select(mode == static_cast<double>(TangentialMode::slip_backward), Lanes(-1.0), Lanes(1.0));
}

}  // namespace

BedSample CohortPaths::advance(double stretch) {
    checkpoints_.clear();
    for (const std::uint32_t k : checkpointed_) {
        checkpoint_count_[k] = 0;
        has_checkpoints_[slot_[k]] = 0.0;
    }
    checkpointed_.clear();
    const double min_stretch = std::min(min_stretch_, stretch);
    std::swap(node_points_, previous_points_);
    previous_points_stretch_ = node_points_stretch_;
    orientation_points(model_, stretch, node_points_);
    node_points_stretch_ = stretch;
    node_ = stretch;
    // Without friction a cohort has no state along the interval: the bed at the node is all there is.
    if (!frictional_) return bed_from(stretch, node_points_, advances_);
    std::swap(state_, start_);
    const Lanes to(stretch), not_kept(none);
    const double stick = static_cast<double>(TangentialMode::stick);
    Sums sums;
    for (std::size_t b = 0; b < pack_pair_.size(); ++b) {
        const std::size_t i = b * lane_count;
        const Lanes from = load_lanes(start_.stretch, i), value = load_lanes(start_.value, i);
        const Lanes mode = load_lanes(start_.mode, i), from_overlap = load_lanes(start_.overlap, i);
        const Lanes weight = load_lanes(weight_, i);
        const LaneMask touched = Lanes(min_stretch) <= load_lanes(touch_stretch_, i);  // ever_touched
        const LaneMask apart_through = min_of(to, from) > load_lanes(apart_, i) + 1e-12;
        const LaneMask live = touched && !apart_through;
        add_where(touched && apart_through, sums.lanes.coordination, weight);
        add_where(touched && apart_through, sums.lanes.fraction_separated, weight);
        Lanes new_value = value, new_overlap = not_kept;
        LaneMask general(false);
        if (any(live)) {
            const Pack pk = pack(b);
            const PairLanes& q = *pk.pair;
            BasicOrientationPoint<Lanes> at;
            const BasicCohortPoint<Lanes> p = pack_point(pk, node_points_, at);
            advances_ += count(live);
            // As settle(): a cap ahead, or (unloading) contact loss in the interval, takes the general path.
            const Lanes cap = load_lanes(cap_, i), contact_end = load_lanes(contact_end_, i);
            general = live && isfinite(cap) && direction_ * (cap - from) > 0.0 && direction_ * (cap - to) <= 0.0;
            const Lanes touching = contact::touching_overlap(q.law, pk.history);
            const LaneMask contact = p.overlap > touching;
            if (direction_ > 0.0) general = general || (live && !contact && isfinite(contact_end) && contact_end > from);
            const LaneMask sticking = mode == stick;
            Lanes tangential = 0.0;
            const LaneMask sliding = live && contact && !sticking;
            if (any(sliding)) {
                const Lanes sign = sign_of(mode);
                const Lanes margin = restick_margin(q.tangential.friction, q.limit_per_stiffness,
                                                    q.elastic_stiffness_ratio, direction_ > 0.0, direction_, p, sign);
                general = general || (sliding && margin > 0.0);
                tangential = select(sliding, sign * q.tangential.friction * p.normal.force, tangential);
            }
            if (any(live && sticking)) {
                const Lanes v = stick_values(pk, from, value, from_overlap, stretch, p, at.factor, general);
                const Lanes limit = direction_ < 0.0 ? q.tangential.friction * p.normal.force
                                                     : q.limit_per_overlap * (p.overlap - touching);
                general = general || (live && sticking && contact && (v > limit || v < -limit));
                new_value = select(live && sticking, v, value);
                tangential = select(live && sticking && contact, direction_ < 0.0 ? v : p.tangential_stiffness * v,
                                    tangential);
            }
            new_overlap = select(live, p.overlap, new_overlap);
            general = general && live;
            const LaneMask fast = live && !general;
            add_cohort(sums.lanes, fast, weight, p, tangential);
            const LaneMask active = fast && p.normal.force > 0.0;
            add_where(active, sums.active, weight);
            add_where(active && !sticking, sums.sliding, weight);
        }
        store_lanes(state_.stretch, i, to);
        store_lanes(state_.value, i, new_value);
        store_lanes(state_.mode, i, mode);
        store_lanes(state_.overlap, i, new_overlap);
        if (!any(general)) continue;
        for (std::size_t l = 0; l < lane_count; ++l) {
            if (!general[l]) continue;
            const std::size_t k = static_cast<std::size_t>(cohort_[i + l]);
            const Cohort& c = model_.cohorts[k];
            State s = state_of(start_, k);
            const CohortPoint p =
                evaluate_cohort_in_phase(*terms_[k].pair, c, problem_.history(k), node_points_[c.orientation]);
            double t = 0.0;
            if (!settle(k, s, stretch, p, t)) {
                advance_cohort(k, s, stretch, p);
                t = tangential_force(k, s, stretch, p);
            }
            put(state_, k, s);
            sums.add_scalar(c, p, t, s.mode != TangentialMode::stick);
        }
    }
    const auto [out, active] = sums.total();
    return finish(out, active, stretch);
}

BedSample CohortPaths::bed_at(double stretch) const {
    orientation_points(model_, stretch, orientations_);
    long evaluated = 0;
    return bed_from(stretch, orientations_, evaluated);
}

BedSample CohortPaths::bed_from(double stretch, const std::vector<OrientationPoint>& points, long& evaluated) const {
    const double min_stretch = std::min(min_stretch_, stretch);
    const Lanes at_stretch(stretch);
    const double stick = static_cast<double>(TangentialMode::stick);
    Sums sums;
    long count_live = 0;
    for (std::size_t b = 0; b < pack_pair_.size(); ++b) {
        const std::size_t i = b * lane_count;
        const Lanes weight = load_lanes(weight_, i);
        const LaneMask touched = Lanes(min_stretch) <= load_lanes(touch_stretch_, i);
        const LaneMask apart_now = at_stretch > load_lanes(apart_, i) + 1e-12;
        add_where(touched && apart_now, sums.lanes.coordination, weight);
        add_where(touched && apart_now, sums.lanes.fraction_separated, weight);
        const LaneMask live = touched && !apart_now;
        if (!any(live)) continue;
        const Pack pk = pack(b);
        const PairLanes& q = *pk.pair;
        BasicOrientationPoint<Lanes> at;
        const BasicCohortPoint<Lanes> p = pack_point(pk, points, at);
        count_live += count(live);
        Lanes tangential = 0.0;
        LaneMask general(false), sliding_mode(false);
        if (frictional_) {
            // A cohort with events in the interval takes its state there from its checkpoints (scalar).
            general = live && load_lanes(has_checkpoints_, i) != 0.0;
            const Lanes from = load_lanes(start_.stretch, i), value = load_lanes(start_.value, i);
            const Lanes mode = load_lanes(start_.mode, i);
            const LaneMask contact = p.overlap > contact::touching_overlap(q.law, pk.history);
            const LaneMask sticking = mode == stick;
            sliding_mode = !sticking;
            const LaneMask sliding = live && contact && !sticking;
            if (any(sliding))
                tangential = select(sliding, sign_of(mode) * q.tangential.friction * p.normal.force, tangential);
            if (any(live && contact && sticking)) {
                const Lanes v = stick_values(pk, from, value, load_lanes(start_.overlap, i), stretch, p, at.factor, general);
                tangential = select(live && contact && sticking, direction_ < 0.0 ? v : p.tangential_stiffness * v,
                                    tangential);
            }
        }
        general = general && live;
        const LaneMask fast = live && !general;
        add_cohort(sums.lanes, fast, weight, p, tangential);
        const LaneMask active = fast && p.normal.force > 0.0;
        add_where(active, sums.active, weight);
        add_where(active && sliding_mode, sums.sliding, weight);
        if (!any(general)) continue;
        for (std::size_t l = 0; l < lane_count; ++l) {
            if (!general[l]) continue;
            const std::size_t k = static_cast<std::size_t>(cohort_[i + l]);
            const Cohort& c = model_.cohorts[k];
            const CohortPoint point = evaluate_cohort_in_phase(*terms_[k].pair, c, problem_.history(k), points[c.orientation]);
            const State s = state_at(k, stretch);
            sums.add_scalar(c, point, tangential_force(k, s, stretch, point),
                            s.mode != TangentialMode::stick);
        }
    }
    evaluated += count_live;
    const auto [out, active] = sums.total();
    return finish(out, active, stretch);
}

void CohortPaths::write_state(double stretch, double* y) {
    if (!frictional_) return;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
        const State s = stretch == node_ ? state_of(state_, k) : state_at(k, stretch);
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
