#include "granpress/medium/compaction_problem.hpp"

#include <algorithm>
#include <cmath>

#include "granpress/medium/kinematics.hpp"

namespace granpress::medium {

CompactionProblem::CompactionProblem(const MediumModel& model, const DieColumn& die)
    : model_(model), die_(die), cohort_count_(static_cast<int>(model.cohorts.size())),
      history_(model.cohorts.size()), mode_(model.cohorts.size(), TangentialMode::inactive) {
    frictional_ = false;
    for (const auto& p : model.pairs) frictional_ = frictional_ || p.law.tangential.friction > 0.0;
}

namespace {
inline bool unloading_form(Phase p) { return p == Phase::unload; }
}  // namespace

double CompactionProblem::tangential_force(std::size_t k, const CohortPoint& p, const double* y) const {
    const double mu = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)].law.tangential.friction;
    switch (mode_[k]) {
    case TangentialMode::inactive: return 0.0;
    case TangentialMode::stick: return unloading_form(phase_) ? p.tangential_stiffness * y[1 + k] : y[1 + k];
    case TangentialMode::slip_forward: return mu * p.normal.force;
    case TangentialMode::slip_backward: return -mu * p.normal.force;
    }
    return 0.0;
}

// > 0 when sticking is admissible for a cohort sliding in direction `sign` (DESIGN 1.6: stick needs
// tan θ ≤ μ kn/kt on loading). Derived per unit forward step: the stick rate of T is −kt du, the
// limit's rate σ μ kn dδ; sticking keeps T inside the cone iff μ kn dδ + σ kt du > 0. Divided by
// kt (T form) or written for ξ = T/kt (unloading, limit μ (E*/4G*)(δ − δp)), so it stays finite
// at onset where kn = kt = 0.
double CompactionProblem::restick_margin(std::size_t k, const CohortPoint& p, double sign) const {
    const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
    const double mu = pair.law.tangential.friction;
    const double overlap_forward = p.overlap_rate * direction_, slip_forward = p.slip_rate * direction_;
    double ratio;
    if (unloading_form(phase_)) ratio = pair.limit_per_stiffness;
    else ratio = p.tangential_stiffness > 0.0 ? p.normal.stiffness / p.tangential_stiffness : pair.elastic_stiffness_ratio;
    return mu * ratio * overlap_forward + sign * slip_forward;
}

BedStress CompactionProblem::bed(double stretch, const double* y, double& sliding) const {
    BedStress b;
    double active = 0.0;
    sliding = 0.0;
    const double min_stretch = std::min(min_stretch_, stretch);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        if (!ever_touched(c, min_stretch)) continue;
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], stretch);
        const double t = frictional_ ? tangential_force(k, p, y) : 0.0;
        add_cohort(b, c, p, t);
        if (p.normal.force > 0.0) {
            active += c.weight;
            if (frictional_ && (mode_[k] == TangentialMode::slip_forward || mode_[k] == TangentialMode::slip_backward))
                sliding += c.weight;
        }
    }
    finish_bed(b, model_, model_.settings.initial_density / stretch);
    sliding = active > 0.0 ? sliding / active : 0.0;
    return b;
}

void CompactionProblem::tangential_forces(double stretch, const double* y, double* out) const {
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const CohortPoint p = evaluate_cohort(model_.pairs[static_cast<std::size_t>(c.pair)], c, history_[k], stretch);
        out[k] = frictional_ ? tangential_force(k, p, y) : 0.0;
    }
}

double CompactionProblem::upper_pressure(double stretch, const double* y) const {
    double sliding = 0.0;
    const BedStress b = bed(stretch, y, sliding);
    return punch_pressures(die_, stretch, b.axial, b.radial, direction_ < 0.0).upper;
}

CurvePoint CompactionProblem::point(double stretch, const double* y) const {
    double sliding = 0.0;
    const BedStress b = bed(stretch, y, sliding);
    const PunchPressures punch = punch_pressures(die_, stretch, b.axial, b.radial, direction_ < 0.0);
    CurvePoint out;
    out.phase = phase_;
    out.stretch = stretch;
    out.relative_density = model_.settings.initial_density / stretch;
    out.axial_pressure = b.axial;
    out.radial_pressure = b.radial;
    out.upper_punch_pressure = punch.upper;
    out.lower_punch_pressure = punch.lower;
    out.coordination_number =
        closure_coordination(model_, b.coordination, model_.settings.initial_density / std::min(min_stretch_, stretch));
    out.fraction_elastic = b.fraction_elastic;
    out.fraction_plastic = b.fraction_plastic;
    out.fraction_unloading = b.fraction_unloading;
    out.fraction_capped = b.fraction_capped;
    out.fraction_separated = b.fraction_separated;
    out.fraction_sliding = sliding;
    out.punch_work = y[0];
    return out;
}

void CompactionProblem::rhs(double stretch, const double* y, double* ydot) {
    double sliding = 0.0;
    const BedStress b = bed(stretch, y, sliding);
    // Work of the upper punch per initial bed volume: dw = −P_upper dλ.
    ydot[0] = -punch_pressures(die_, stretch, b.axial, b.radial, direction_ < 0.0).upper;
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        if (mode_[k] != TangentialMode::stick) {
            ydot[1 + k] = 0.0;
            continue;
        }
        const Cohort& c = model_.cohorts[k];
        const CohortPoint p = evaluate_cohort(model_.pairs[static_cast<std::size_t>(c.pair)], c, history_[k], stretch);
        // Stick: dT = −kt du (seed eq. 6, incremental, DESIGN 1.4); unloading in ξ = T/kt: dξ = −du.
        ydot[1 + k] = unloading_form(phase_) ? -p.slip_rate : -p.tangential_stiffness * p.slip_rate;
    }
}

void CompactionProblem::roots(double stretch, const double* y, double* g) {
    g[0] = stop_pressure_ > 0.0 ? upper_pressure(stretch, y) - stop_pressure_ : 1.0;
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        double* gk = g + 1 + 2 * k;
        // Inactive and sliding cohorts share the directions (rising, any) and signs (g0 < 0, g1 > 0),
        // so that onset and contact loss of a sliding contact need no restart of the integrator.
        gk[0] = -1.0;
        gk[1] = 1.0;
        if (mode_[k] == TangentialMode::inactive) continue;
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], stretch);
        const double mu = pair.law.tangential.friction;
        if (mode_[k] == TangentialMode::stick) {
            // Slip onset: |T| reaches μ Fn (in the ξ form: |ξ| reaches μ Fn/kt = μ (E*/4G*)(δ − δp)).
            const double limit = unloading_form(phase_)
                                     ? mu * pair.limit_per_stiffness *
                                           (p.overlap - contact::touching_overlap(pair.law.normal, history_[k]))
                                     : mu * p.normal.force;
            gk[0] = limit - y[1 + k];
            gk[1] = limit + y[1 + k];
        } else {
            // Re-stick: the stick rate falls back inside the cone.
            gk[0] = restick_margin(k, p, mode_[k] == TangentialMode::slip_forward ? 1.0 : -1.0);
        }
    }
}

void CompactionProblem::absolute_tolerances(double* atol) const {
    // Work per volume: 1e-6 J/m³ is far below any pressure × strain of interest.
    atol[0] = 1e-6;
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
        // Tangential forces to 1e-9 of the force at 1e-3 relative overlap (the yield force scale of
        // granules); in the ξ form (metres) the same force over the tangential stiffness there.
        const double overlap = 1e-3 * pair.contact_distance;
        const double force = pair.law.normal.hertz_coefficient * overlap * std::sqrt(overlap);
        const double stiffness = contact::tangential_stiffness(pair.law.tangential,
                                                               std::sqrt(pair.law.normal.effective_radius * overlap));
        atol[1 + k] = 1e-9 * (unloading_form(phase_) ? force / stiffness : force);
    }
}

void CompactionProblem::root_directions(int* directions) const {
    directions[0] = direction_ < 0.0 ? 1 : -1;  // loading: pressure rises to the target; unloading: falls
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        int* d = directions + 1 + 2 * k;
        if (mode_[k] == TangentialMode::stick) d[0] = d[1] = -1;  // |T| reaching μFn from inside
        else d[0] = 1, d[1] = 0;  // re-stick margin becoming positive (inactive: constant −1, never)
    }
}

void CompactionProblem::begin_phase(Phase phase, double stretch, double* y) {
    const bool old_xi = unloading_form(phase_), new_xi = unloading_form(phase);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], stretch);
        if (frictional_) {
            const double t = tangential_force(k, p, y);
            y[1 + k] = new_xi ? (p.tangential_stiffness > 0.0 ? t / p.tangential_stiffness : 0.0) : t;
            (void)old_xi;
        }
        history_[k] = p.normal.history;  // exact: δ is monotone in λ within each phase
        // A separated contact forgets its history beyond g_hist (DESIGN 1.2): checked at reload.
        if (phase == Phase::reload &&
            contact::history_expired(pair.law.normal, history_[k], p.overlap, pair.law.history_gap)) {
            history_[k] = contact::NormalHistory{};
            mode_[k] = TangentialMode::inactive;
            if (frictional_) y[1 + k] = 0.0;
        }
    }
    min_stretch_ = std::min(min_stretch_, stretch);
    phase_ = phase;
    direction_ = phase == Phase::unload ? 1.0 : -1.0;
    update_modes(stretch, y);
}

std::vector<double> CompactionProblem::breakpoints(double stretch, double limit) const {
    std::vector<double> out;
    // Frictionless, the right-hand side (the punch work) is continuous: no modes, no breakpoints.
    if (!frictional_) return out;
    auto consider = [&](const PairType& pair, const Cohort& c, double overlap) {
        const double l = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine, overlap);
        if (!std::isfinite(l)) return;
        if (direction_ < 0.0 ? (l < stretch && l > limit) : (l > stretch && l < limit)) out.push_back(l);
    };
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const contact::NormalLaw& law = pair.law.normal;
        const contact::NormalHistory& h = history_[k];
        consider(pair, c, contact::touching_overlap(law, h));  // onset / re-contact / contact loss
        if (direction_ < 0.0) {
            if (h.max_overlap > 0.0) consider(pair, c, h.max_overlap);  // rejoins the plastic line
            if (h.max_overlap < law.yield_overlap && std::isfinite(law.yield_overlap)) consider(pair, c, law.yield_overlap);
            if (h.max_overlap < law.max_plastic_overlap && std::isfinite(law.max_plastic_overlap))
                consider(pair, c, law.max_plastic_overlap);  // the cap: kn jumps, sliders may re-stick
        }
    }
    if (direction_ < 0.0) std::sort(out.begin(), out.end(), std::greater<>());
    else std::sort(out.begin(), out.end());
    // Breakpoints closer than this are one (a whole orientation row of births shares its λb).
    out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < 1e-13; }), out.end());
    return out;
}

bool CompactionProblem::update_modes(double stretch, double* y) {
    bool changed = false;
    // Decide just past the point, in the direction of motion: onsets and the cap are exactly here.
    const double probe = stretch + direction_ * 1e-11;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], probe);
        const bool in_contact = p.overlap > contact::touching_overlap(pair.law.normal, history_[k]);
        TangentialMode next = mode_[k];
        if (!in_contact) {
            next = TangentialMode::inactive;
        } else if (!frictional_) {
            next = TangentialMode::slip_forward;  // μ = 0: T = μ Fn = 0
        } else if (mode_[k] == TangentialMode::inactive) {
            // Onset with T = 0: stick if the stick rate stays inside the cone, else slide at once.
            const double sign = direction_ < 0.0 ? 1.0 : -1.0;
            next = restick_margin(k, p, sign) > 0.0 ? TangentialMode::stick
                                                     : (sign > 0.0 ? TangentialMode::slip_forward
                                                                   : TangentialMode::slip_backward);
            y[1 + k] = 0.0;
        } else if (mode_[k] != TangentialMode::stick) {
            const double sign = mode_[k] == TangentialMode::slip_forward ? 1.0 : -1.0;
            if (restick_margin(k, p, sign) > 0.0) {
                const CohortPoint here = evaluate_cohort(pair, c, history_[k], stretch);
                const double t = tangential_force(k, here, y);
                next = TangentialMode::stick;
                y[1 + k] = unloading_form(phase_) ? (here.tangential_stiffness > 0.0 ? t / here.tangential_stiffness : 0.0) : t;
            }
        }
        if (next == TangentialMode::inactive && frictional_) y[1 + k] = 0.0;
        // Only a switch into or out of sticking changes the right-hand side or the event directions.
        if (next != mode_[k] && (next == TangentialMode::stick || mode_[k] == TangentialMode::stick)) changed = true;
        mode_[k] = next;
    }
    return changed;
}

void CompactionProblem::apply_events(const int* flags, double stretch, double* y) {
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const int onset_forward = flags[1 + 2 * k], onset_backward = flags[2 + 2 * k];
        if (!onset_forward && !onset_backward) continue;
        if (mode_[k] == TangentialMode::stick) {
            // Slide only if sticking cannot keep T inside the cone from here on; else stay stuck at the limit.
            const Cohort& c = model_.cohorts[k];
            const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
            const double sign = onset_forward ? 1.0 : -1.0;
            const CohortPoint ahead = evaluate_cohort(pair, c, history_[k], stretch + direction_ * 1e-11);
            if (restick_margin(k, ahead, sign) <= 0.0)
                mode_[k] = onset_forward ? TangentialMode::slip_forward : TangentialMode::slip_backward;
        } else if (mode_[k] != TangentialMode::inactive && onset_forward) {
            const Cohort& c = model_.cohorts[k];
            const CohortPoint here = evaluate_cohort(model_.pairs[static_cast<std::size_t>(c.pair)], c, history_[k], stretch);
            const double t = tangential_force(k, here, y);
            mode_[k] = TangentialMode::stick;
            y[1 + k] = unloading_form(phase_) ? (here.tangential_stiffness > 0.0 ? t / here.tangential_stiffness : 0.0) : t;
        }
    }
}

}  // namespace granpress::medium
