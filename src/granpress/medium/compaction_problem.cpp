#include "granpress/medium/compaction_problem.hpp"

#include <algorithm>
#include <cmath>

#include "granpress/medium/kinematics.hpp"

namespace granpress::medium {

CompactionProblem::CompactionProblem(const MediumModel& model, const DieColumn& die)
    : model_(model), die_(die), cohort_count_(static_cast<int>(model.cohorts.size())),
      history_(model.cohorts.size()), noise_floor_(model.cohorts.size(), 0.0),
      mode_(model.cohorts.size(), TangentialMode::slip_forward), orientations_(model.orientation_cosines.size()) {
    frictional_ = false;
    for (const auto& p : model.pairs) frictional_ = frictional_ || p.law.tangential.friction > 0.0;
}

bool CompactionProblem::in_contact(std::size_t k, const CohortPoint& p) const {
    const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
    return p.overlap > contact::touching_overlap(pair.law.normal, history_[k]);
}

double CompactionProblem::tangential_force(std::size_t k, const CohortPoint& p, const double* y) const {
    const double mu = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)].law.tangential.friction;
    // Out of contact T = 0. The mode of a cohort not yet touching is its onset mode, decided in
    // closed form at the phase start: both branches give T → 0 at onset (Fn → 0, kt → 0), so first
    // touch and contact loss are continuous and need no restart (DESIGN 1.6 onset breakpoints).
    if (!in_contact(k, p)) return 0.0;
    switch (mode_[k]) {
    case TangentialMode::stick: return unloading_form(phase_) ? p.tangential_stiffness * y[1 + k] : y[1 + k];
    case TangentialMode::slip_forward: return mu * p.normal.force;
    case TangentialMode::slip_backward: return -mu * p.normal.force;
    }
    return 0.0;
}

BedStress CompactionProblem::bed(double stretch, const double* y, double& sliding, double* ydot, double* g) const {
    // One sweep over the cohorts serves the stress, the right-hand side and the event functions:
    // each cohort's contact law is evaluated once per call.
    BedStress b;
    double active = 0.0;
    sliding = 0.0;
    const double min_stretch = std::min(min_stretch_, stretch);
    orientation_points(model_, stretch, orientations_);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const bool touched = ever_touched(c, min_stretch);
        if (!touched && !(frictional_ && (ydot || g))) continue;
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort_in_phase(pair, c, history_[k], orientations_[c.orientation]);
        const bool contact = in_contact(k, p);
        if (touched) {
            const double t = frictional_ ? tangential_force(k, p, y) : 0.0;
            add_cohort(b, c, p, t);
            if (p.normal.force > 0.0) {
                active += c.weight;
                if (frictional_ && mode_[k] != TangentialMode::stick) sliding += c.weight;
            }
        }
        if (!frictional_) continue;
        cohort_terms(k, p, contact, y, ydot ? ydot + 1 + k : nullptr, g ? g + 1 + 2 * k : nullptr);
    }
    finish_bed(b, model_, model_.settings.initial_density / stretch);
    sliding = active > 0.0 ? sliding / active : 0.0;
    return b;
}

void CompactionProblem::cohort_terms(std::size_t k, const CohortPoint& p, bool contact, const double* y, double* rate,
                                     double* gk) const {
    const bool xi = unloading_form(phase_);
    if (rate) {
        // Stick: dT = −kt du (seed eq. 6, incremental, DESIGN 1.4); unloading in ξ = T/kt: dξ = −du.
        // Continuous at first touch (kt = 0 there).
        *rate = mode_[k] != TangentialMode::stick || !contact ? 0.0
                : xi                                         ? -p.slip_rate
                                                             : -p.tangential_stiffness * p.slip_rate;
    }
    if (!gk) return;
    const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
    if (!contact) {
        // Out of contact: values on the safe side of each function's counted direction.
        gk[0] = mode_[k] == TangentialMode::stick ? 1.0 : -1.0;
        gk[1] = 1.0;
    } else if (mode_[k] == TangentialMode::stick) {
        // Slip onset: |T| reaches μ Fn (in the ξ form: |ξ| reaches μ Fn/kt = μ (E*/4G*)(δ − δp)).
        // Normalised by the limit: at first touch T and μFn both vanish as (δ − δp)^{3/2} while
        // their ratio stays finite; below a thousand absolute tolerances T is noise: no event.
        const double mu = pair.law.tangential.friction;
        const double limit = xi ? mu * pair.limit_per_stiffness *
                                      (p.overlap - contact::touching_overlap(pair.law.normal, history_[k]))
                                : mu * p.normal.force;
        const double ratio = y[1 + k] / std::max(limit, noise_floor_[k]);
        gk[0] = 1.0 - ratio;
        gk[1] = 1.0 + ratio;
    } else {
        // Re-stick: the stick rate falls back inside the cone.
        gk[0] = restick_margin(k, p, mode_[k] == TangentialMode::slip_forward ? 1.0 : -1.0);
        gk[1] = 1.0;
    }
}

void CompactionProblem::cohort_rhs(std::size_t k, double stretch, const double* y, double* rate) const {
    const Cohort& c = model_.cohorts[k];
    const CohortPoint p = evaluate_cohort_in_phase(model_.pairs[static_cast<std::size_t>(c.pair)], c, history_[k], stretch);
    cohort_terms(k, p, in_contact(k, p), y, rate, nullptr);
}

void CompactionProblem::cohort_roots(std::size_t k, double stretch, const double* y, double* g2) const {
    const Cohort& c = model_.cohorts[k];
    const CohortPoint p = evaluate_cohort_in_phase(model_.pairs[static_cast<std::size_t>(c.pair)], c, history_[k], stretch);
    cohort_terms(k, p, in_contact(k, p), y, nullptr, g2);
}

void CompactionProblem::cohort_directions(std::size_t k, int* d) const {
    if (mode_[k] == TangentialMode::stick) d[0] = d[1] = -1;  // |T| reaching μFn from inside
    else d[0] = 1, d[1] = 0;                                  // re-stick margin becoming positive
}

void CompactionProblem::tangential_forces(double stretch, const double* y, double* out) const {
    orientation_points(model_, stretch, orientations_);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort_in_phase(pair, c, history_[k], orientations_[c.orientation]);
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
    CurvePoint out = curve_point(phase_, stretch, model_.settings.initial_density, b, punch);
    out.coordination_number =
        closure_coordination(model_, b.coordination, model_.settings.initial_density / std::min(min_stretch_, stretch));
    out.fraction_sliding = sliding;
    out.punch_work = y[0];
    return out;
}

void CompactionProblem::rhs(double stretch, const double* y, double* ydot) {
    double sliding = 0.0;
    const BedStress b = bed(stretch, y, sliding, ydot, nullptr);
    // Work of the upper punch per initial bed volume: dw = −P_upper dλ.
    ydot[0] = -punch_pressures(die_, stretch, b.axial, b.radial, direction_ < 0.0).upper;
}

void CompactionProblem::roots(double stretch, const double* y, double* g) {
    double sliding = 0.0;
    const BedStress b = bed(stretch, y, sliding, nullptr, g);
    g[0] = stop_pressure_ > 0.0
               ? punch_pressures(die_, stretch, b.axial, b.radial, direction_ < 0.0).upper - stop_pressure_
               : 1.0;
}

double CompactionProblem::tangential_tolerance(std::size_t k) const {
    const PairType& pair = model_.pairs[static_cast<std::size_t>(model_.cohorts[k].pair)];
    // Tangential forces to 1e-9 of the force at 1e-3 relative overlap (the yield force scale of
    // granules); in the ξ form (metres) the same force over the tangential stiffness there.
    const double overlap = 1e-3 * pair.contact_distance;
    const double force = pair.law.normal.hertz_coefficient * overlap * std::sqrt(overlap);
    const double stiffness =
        contact::tangential_stiffness(pair.law.tangential, std::sqrt(pair.law.normal.effective_radius * overlap));
    return 1e-9 * (unloading_form(phase_) ? force / stiffness : force);
}

void CompactionProblem::absolute_tolerances(double* atol) const {
    // Work per volume: 1e-6 J/m³ is far below any pressure × strain of interest.
    atol[0] = 1e-6;
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) atol[1 + k] = tangential_tolerance(k);
}

void CompactionProblem::root_directions(int* directions) const {
    directions[0] = direction_ < 0.0 ? 1 : -1;  // loading: pressure rises to the target; unloading: falls
    if (!frictional_) return;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) cohort_directions(k, directions + 1 + 2 * k);
}

void CompactionProblem::begin_phase(Phase phase, double stretch, double* y) {
    const bool old_xi = unloading_form(phase_), new_xi = unloading_form(phase);
    orientation_points(model_, stretch, orientations_);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], orientations_[c.orientation]);
        if (frictional_) {
            const double t = tangential_force(k, p, y);
            y[1 + k] = new_xi ? (p.tangential_stiffness > 0.0 ? t / p.tangential_stiffness : 0.0) : t;
            (void)old_xi;
        }
        history_[k] = p.normal.history;  // exact: δ is monotone in λ within each phase
        // A separated contact forgets its history beyond g_hist (DESIGN 1.2): checked at reload.
        // Only once the centres are beyond first touch (δ < 0) as well: forgetting the plastic
        // flattening of a pair whose undeformed spheres still overlap would give it a spurious
        // virgin Hertz force of that overlap on reloading (a jump of several MPa in the curve).
        if (phase == Phase::reload && p.overlap < 0.0 &&
            contact::history_expired(pair.law.normal, history_[k], p.overlap, pair.law.history_gap)) {
            history_[k] = contact::NormalHistory{};
            if (frictional_) y[1 + k] = 0.0;
        }
    }
    min_stretch_ = std::min(min_stretch_, stretch);
    phase_ = phase;
    direction_ = phase == Phase::unload ? 1.0 : -1.0;
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) noise_floor_[k] = 1e3 * tangential_tolerance(k);
    update_modes(stretch, y);
    if (!frictional_) return;
    // Onset modes of the cohorts not touching yet, at their closed-form first-touch stretch.
    // (update_modes left the orientation nodes just past `stretch` in ahead_.)
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) {
        const Cohort& c = model_.cohorts[k];
        const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
        if (in_contact(k, evaluate_cohort(pair, c, history_[k], ahead_[c.orientation]))) continue;
        y[1 + k] = 0.0;
        mode_[k] = TangentialMode::slip_forward;  // never touches in this phase: T stays 0 whatever the mode
        if (direction_ > 0.0) continue;           // unloading opens contacts, it never closes one
        const double onset = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine,
                                                contact::touching_overlap(pair.law.normal, history_[k]));
        if (!std::isfinite(onset)) continue;
        const CohortPoint p = evaluate_cohort(pair, c, history_[k], onset - 1e-11);
        if (restick_margin(k, p, 1.0) > 0.0) mode_[k] = TangentialMode::stick;
    }
}

void CompactionProblem::cohort_breakpoints(std::size_t k, double stretch, double limit, std::vector<double>& out) const {
    if (!frictional_) return;
    const Cohort& c = model_.cohorts[k];
    const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
    const contact::NormalLaw& law = pair.law.normal;
    // Onset, contact loss, yield and rejoining the plastic line keep the right-hand side and the
    // event functions continuous (see tangential_force): no stop needed. At the cap kn jumps by
    // √(δe/δy), so a sliding cohort may re-stick there without load reversal: stop exactly.
    if (!(direction_ < 0.0 && history_[k].max_overlap < law.max_plastic_overlap && std::isfinite(law.max_plastic_overlap)))
        return;
    const double l = stretch_at_overlap(pair.contact_distance, c.initial_distance, c.orientation_cosine,
                                        law.max_plastic_overlap);
    if (std::isfinite(l) && l < stretch && l > limit) out.push_back(l);
}

std::vector<double> CompactionProblem::breakpoints(double stretch, double limit) const {
    std::vector<double> out;
    // Frictionless, the right-hand side (the punch work) is continuous: no modes, no breakpoints.
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) cohort_breakpoints(k, stretch, limit, out);
    if (direction_ < 0.0) std::sort(out.begin(), out.end(), std::greater<>());
    else std::sort(out.begin(), out.end());
    // Breakpoints closer than this are one (a whole orientation row of births shares its λb).
    out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < 1e-13; }), out.end());
    return out;
}

bool CompactionProblem::update_mode(std::size_t k, double stretch, double* y) {
    const Cohort& c = model_.cohorts[k];
    return update_mode(k, stretch, y, orientation_point(stretch + direction_ * 1e-11, c.orientation_cosine,
                                                        model_.orientation_sines[static_cast<std::size_t>(c.orientation)]));
}

bool CompactionProblem::update_mode(std::size_t k, double stretch, double* y, const OrientationPoint& ahead) {
    // Decide just past the point, in the direction of motion: the cap is exactly here.
    const Cohort& c = model_.cohorts[k];
    const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
    if (!frictional_) {
        mode_[k] = TangentialMode::slip_forward;  // μ = 0: T = μ Fn = 0
        return false;
    }
    const CohortPoint p = evaluate_cohort(pair, c, history_[k], ahead);
    if (!in_contact(k, p) || mode_[k] == TangentialMode::stick) return false;  // onsets: begin_phase
    const double sign = mode_[k] == TangentialMode::slip_forward ? 1.0 : -1.0;
    if (restick_margin(k, p, sign) <= 0.0) return false;
    const CohortPoint here = evaluate_cohort(pair, c, history_[k], stretch);
    const double t = tangential_force(k, here, y);
    mode_[k] = TangentialMode::stick;
    y[1 + k] = unloading_form(phase_) ? (here.tangential_stiffness > 0.0 ? t / here.tangential_stiffness : 0.0) : t;
    return true;
}

bool CompactionProblem::update_modes(double stretch, double* y) {
    bool changed = false;
    orientation_points(model_, stretch + direction_ * 1e-11, ahead_);
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k)
        changed = update_mode(k, stretch, y, ahead_[static_cast<std::size_t>(model_.cohorts[k].orientation)]) || changed;
    return changed;
}

void CompactionProblem::apply_event(std::size_t k, int onset_forward, int onset_backward, double stretch, double* y) {
    if (!frictional_ || (!onset_forward && !onset_backward)) return;
    const Cohort& c = model_.cohorts[k];
    const PairType& pair = model_.pairs[static_cast<std::size_t>(c.pair)];
    if (mode_[k] == TangentialMode::stick) {
        // Slide only if sticking cannot keep T inside the cone from here on; else stay stuck at the limit.
        const double sign = onset_forward ? 1.0 : -1.0;
        const CohortPoint ahead = evaluate_cohort(pair, c, history_[k], stretch + direction_ * 1e-11);
        if (restick_margin(k, ahead, sign) <= 0.0)
            mode_[k] = onset_forward ? TangentialMode::slip_forward : TangentialMode::slip_backward;
    } else if (onset_forward) {
        const CohortPoint here = evaluate_cohort(pair, c, history_[k], stretch);
        const double t = tangential_force(k, here, y);
        mode_[k] = TangentialMode::stick;
        y[1 + k] = unloading_form(phase_) ? (here.tangential_stiffness > 0.0 ? t / here.tangential_stiffness : 0.0) : t;
    }
}

void CompactionProblem::apply_events(const int* flags, double stretch, double* y) {
    for (std::size_t k = 0; k < model_.cohorts.size(); ++k) apply_event(k, flags[1 + 2 * k], flags[2 + 2 * k], stretch, y);
}

}  // namespace granpress::medium
