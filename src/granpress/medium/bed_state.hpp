#pragma once
// Evaluating the cohorts at a stretch: affine overlap → the shared contact law → Love–Weber stress
// (DESIGN 1.6). Header-only and allocation-free: this is the inner loop of every solver.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "granpress/contact/normal.hpp"
#include "granpress/contact/tangential.hpp"
#include "granpress/medium/kinematics.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::medium {

// Geometry and normal force of one cohort at stretch λ, with the normal history it had at the
// start of the current phase (δ is monotone in λ within a phase, so that history is exact).
// `Real`: double for one cohort, Lanes for one cohort per lane (core/lanes.hpp), here and below.
template <class Real>
struct BasicCohortPoint {
    Real overlap = 0.0;             // δ
    Real branch_length = 0.0;       // |l| = r·s = (Ra + Rb) − δ
    Real cos_theta = 0.0, sin_theta = 0.0;  // current orientation to the axis
    Real overlap_rate = 0.0;        // dδ/dλ = −r λ c²/s (< 0: overlap grows as λ falls)
    Real slip_rate = 0.0;           // du/dλ along t̂ = (−cos θ ρ̂ + sin θ ẑ): r c sin θ
    contact::BasicNormalState<Real> normal;  // force, stiffness, contact radius, regime, updated history
    Real tangential_stiffness = 0.0;  // kt = (16/3) G* a
};
using CohortPoint = BasicCohortPoint<double>;

// The kinematics every cohort of one orientation node shares at stretch λ. The affine map scales a
// pair's geometry by its initial distance r only, so a sweep over the cohorts takes this node's root
// and four divisions once per node (orientation_points) instead of once per cohort.
template <class Real>
struct BasicOrientationPoint {
    Real cosine = 0.0;           // c = cos θ0
    Real factor = 1.0;           // s(λ, c)
    Real closed = 0.0;           // 1 − s, without cancellation (closed_fraction)
    Real factor_rate = 0.0;      // ds/dλ = λc²/s
    Real cos_theta = 0.0, sin_theta = 0.0;  // current orientation to the axis
};
using OrientationPoint = BasicOrientationPoint<double>;

// `sine` = orientation_sine(c).
template <class Real>
inline BasicOrientationPoint<Real> orientation_point(const Real& stretch, const Real& cosine, const Real& sine) {
    const Real s = stretch_factor(stretch, cosine);
    return {cosine, s, closed_fraction(stretch, cosine, s), stretch_factor_rate(stretch, cosine, s),
            current_cosine(stretch, cosine, s), current_sine(sine, s)};
}

// Every orientation node of the model at one stretch, indexed by Cohort::orientation. Allocates
// nothing if `out` already has a place for each node.
inline void orientation_points(const MediumModel& model, double stretch, std::vector<OrientationPoint>& out) {
    out.resize(model.orientation_cosines.size());
    for (std::size_t j = 0; j < out.size(); ++j)
        out[j] = orientation_point(stretch, model.orientation_cosines[j], model.orientation_sines[j]);
}

// The cohort's overlap at its orientation node's point `at` (affine_overlap, without cancellation):
// `initial_distance` r, `contact_distance` Ra + Rb.
template <class Real>
inline Real cohort_overlap(const Real& contact_distance, const Real& initial_distance,
                           const BasicOrientationPoint<Real>& at) {
    return initial_distance * at.closed - (initial_distance - contact_distance);
}
inline double cohort_overlap(const PairType& pair, const Cohort& cohort, const OrientationPoint& at) {
    return cohort_overlap(pair.contact_distance, cohort.initial_distance, at);
}

namespace detail {
// One cohort (or one per lane) of the pair laws `law` (its cap branch `cap`) and `tangential`, at
// initial distance r, at its orientation node's point `at`.
template <bool update_history, class Real>
[[gnu::always_inline]] inline BasicCohortPoint<Real> cohort_point(
    const contact::BasicNormalLaw<Real>& law, const contact::BasicUnloadingBranch<Real>& cap,
    const contact::BasicTangentialLaw<Real>& tangential, const Real& contact_distance, const Real& r,
    const contact::BasicNormalHistory<Real>& history, const BasicOrientationPoint<Real>& at) {
    BasicCohortPoint<Real> p;
    p.branch_length = r * at.factor;
    p.overlap = cohort_overlap(contact_distance, r, at);
    p.cos_theta = at.cos_theta;
    p.sin_theta = at.sin_theta;
    p.overlap_rate = -r * at.factor_rate;
    p.slip_rate = r * at.cosine * p.sin_theta;
    p.normal = contact::detail::evaluate_normal<update_history>(law, p.overlap, history, [&cap] { return cap; });
    p.tangential_stiffness = contact::tangential_stiffness(tangential, p.normal.contact_radius);
    return p;
}
template <bool update_history>
inline CohortPoint cohort_point(const PairType& pair, const Cohort& cohort, const contact::NormalHistory& history,
                                const OrientationPoint& at) {
    return cohort_point<update_history>(pair.law.normal, pair.cap_branch, pair.law.tangential,
                                        pair.contact_distance, cohort.initial_distance, history, at);
}
}  // namespace detail

// `at` is the cohort's orientation node at the stretch of evaluation.
inline CohortPoint evaluate_cohort(const PairType& pair, const Cohort& cohort, const contact::NormalHistory& history,
                                   const OrientationPoint& at) {
    return detail::cohort_point<true>(pair, cohort, history, at);  // the shared law
}
// The same doubles for one cohort at any stretch; `sine` = orientation_sine(cohort.orientation_cosine),
// for a caller that keeps it.
inline CohortPoint evaluate_cohort(const PairType& pair, const Cohort& cohort, const contact::NormalHistory& history,
                                   double stretch, double sine) {
    return evaluate_cohort(pair, cohort, history, orientation_point(stretch, cohort.orientation_cosine, sine));
}
inline CohortPoint evaluate_cohort(const PairType& pair, const Cohort& cohort, const contact::NormalHistory& history,
                                   double stretch) {
    return evaluate_cohort(pair, cohort, history, stretch, orientation_sine(cohort.orientation_cosine));
}

// The same point with p.normal.history = `history` as given: what a sweep along a phase needs, since
// the history at the phase start is exact through the phase and advances only at its start.
inline CohortPoint evaluate_cohort_in_phase(const PairType& pair, const Cohort& cohort,
                                            const contact::NormalHistory& history, const OrientationPoint& at) {
    return detail::cohort_point<false>(pair, cohort, history, at);
}
inline CohortPoint evaluate_cohort_in_phase(const PairType& pair, const Cohort& cohort,
                                            const contact::NormalHistory& history, double stretch, double sine) {
    return evaluate_cohort_in_phase(pair, cohort, history, orientation_point(stretch, cohort.orientation_cosine, sine));
}
inline CohortPoint evaluate_cohort_in_phase(const PairType& pair, const Cohort& cohort,
                                            const contact::NormalHistory& history, double stretch) {
    return evaluate_cohort_in_phase(pair, cohort, history, stretch, orientation_sine(cohort.orientation_cosine));
}

// Bulk state of the bed. Stresses are compression-positive Cauchy stresses, Pa. `Real`: double, or
// Lanes for partial sums one per lane.
template <class Real>
struct BasicBedStress {
    Real axial = 0.0;   // σzz
    Real radial = 0.0;  // σrr
    Real coordination = 0.0;  // contacts ever formed per particle
    // Shares of those contacts by regime of the shared law.
    Real fraction_elastic = 0.0, fraction_plastic = 0.0, fraction_unloading = 0.0, fraction_capped = 0.0,
         fraction_separated = 0.0;
};
using BedStress = BasicBedStress<double>;

// Adds one cohort of weight w (contacts per particle) with tangential force T along t̂ (force on the
// second particle, DESIGN 1.6), where `in` holds: σ += (N_v/2) w f ⊗ l with f = Fn n + T t̂,
// l = |l| n, averaged over the azimuth (σrr takes half of the in-plane part). The tangential part
// adds +T|l| sinθ cosθ to σzz and −½ of it to each lateral component, so it leaves the trace unchanged.
template <class Real>
[[gnu::always_inline]] inline void add_cohort(BasicBedStress<Real>& bed, const MaskOf<Real>& in, const Real& w,
                                              const BasicCohortPoint<Real>& p, const Real& tangential_force) {
    using contact::Regime;
    const Real fn = p.normal.force * p.branch_length;
    const Real ft = tangential_force * p.branch_length * p.sin_theta * p.cos_theta;
    add_where(in, bed.axial, w * (fn * p.cos_theta * p.cos_theta + ft));
    add_where(in, bed.radial, w * (0.5 * fn * p.sin_theta * p.sin_theta - 0.5 * ft));
    add_where(in, bed.coordination, w);
    auto in_regime = [&](Regime r) { return in && p.normal.regime == contact::regime_value<Real>(r); };
    add_where(in_regime(Regime::elastic), bed.fraction_elastic, w);
    add_where(in_regime(Regime::plastic), bed.fraction_plastic, w);
    add_where(in_regime(Regime::unloading), bed.fraction_unloading, w);
    add_where(in_regime(Regime::capped), bed.fraction_capped, w);
    add_where(in_regime(Regime::separated), bed.fraction_separated, w);
}
inline void add_cohort(BedStress& bed, const Cohort& cohort, const CohortPoint& p, double tangential_force) {
    add_cohort(bed, true, cohort.weight, p, tangential_force);
}

// Sums → stresses: N_v = D·particles_per_solid_volume particles per volume, and σ = (N_v/2) Σ w f l
// (each contact shared by two particles; monodisperse this is 3DZ/(8πR³) ⟨f l⟩, DESIGN 1.6).
inline void finish_bed(BedStress& bed, const MediumModel& model, double relative_density) {
    const double factor = 0.5 * relative_density * model.particles_per_solid_volume;
    bed.axial *= factor;
    bed.radial *= factor;
    if (bed.coordination > 0.0) {
        const double z = bed.coordination;
        bed.fraction_elastic /= z;
        bed.fraction_plastic /= z;
        bed.fraction_unloading /= z;
        bed.fraction_capped /= z;
        bed.fraction_separated /= z;
    }
}

// Has the cohort ever been in contact by the time the stretch has fallen to `min_stretch`?
inline bool ever_touched(const Cohort& cohort, double min_stretch) { return min_stretch <= cohort.touch_stretch; }

// The closure's coordination number: the linear closure's own Z0 + k(Dmax − D0) (DESIGN 1.6),
// the neighbour shell's count of pairs closed so far (an output).
inline double closure_coordination(const MediumModel& model, double counted, double max_density) {
    const ClosureSettings& c = model.settings.closure;
    if (c.kind != ClosureKind::linear) return counted;
    const double d = std::min(max_density, c.birth_density_limit);
    return c.initial_coordination + c.coordination_slope * std::max(0.0, d - model.settings.initial_density);
}

}  // namespace granpress::medium
