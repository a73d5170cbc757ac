#pragma once
// The stick solutions of one cohort under the affine kinematics (DESIGN 1.4, 1.6), without an ODE
// integrator. Along a phase the sliding displacement is u(λ) = r b asinh(λc/b) (b = √(1 − c²): from
// du/dλ = r c sinθ = r c b/s and s² = b² + λ²c²), and du/dδ = −tan θ with tan θ = b/(λc).
// - Unloading, ξ = T/kt (the incremental law with kt scaling, dξ = −du): ξ falls by Δu, closed form.
// - Loading and reloading, dT = −kt du = kt tan θ dδ: with kt = (16/3)G* √(Rb(δ − δ0)) on each
//   contact-radius form (Rb, δ0) of the branch, w = √(δ − δ0) turns the integral into
//   2 (16/3)G* √Rb ∫ w² tan θ(δ0 + w²) dw: smooth in w (the √ of first touch is gone), so
//   Gauss–Legendre reaches rounding with a few nodes. (In closed form it is an elliptic integral.)
// Pure inline functions, no state, no allocation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "granpress/contact/normal.hpp"
#include "granpress/core/lanes.hpp"
#include "granpress/medium/kinematics.hpp"

namespace granpress::medium {

// The affine geometry of one cohort in the forms the stick solutions need. `Real`: double for one
// cohort, Lanes for one cohort per lane (core/lanes.hpp), here and below: each lane computes the
// scalar function's operations in its order (the same doubles, tested).
template <class Real>
struct BasicCohortGeometry {
    Real contact_distance = 0.0;  // Ra + Rb
    Real initial_distance = 0.0;  // r
    Real initial_gap = 0.0;       // r − (Ra + Rb), kept apart: exact 0 for contacts touching at D0
    Real cosine = 0.0;            // c = cos θ0
    Real sine = 0.0;              // b = √(1 − c²)
    // Constants of tan θ(δ), kept so that the loading quadrature's integrand takes one division.
    Real inverse_distance = 0.0;  // 1/r
    Real inverse_cosine2 = 0.0;   // 1/c²
    Real initial_tangent = 0.0;   // tan θ0 = b/c
};
using CohortGeometry = BasicCohortGeometry<double>;

inline CohortGeometry cohort_geometry(double contact_distance, double initial_distance, double cosine) {
    const double sine = orientation_sine(cosine);
    return {contact_distance, initial_distance, initial_distance - contact_distance, cosine, sine,
            1.0 / initial_distance, 1.0 / (cosine * cosine), sine / cosine};
}

// The overlap without cancellation (affine_overlap): the stick increment over a scan interval is a
// difference of such overlaps.
template <class Real>
inline Real cohort_overlap(const BasicCohortGeometry<Real>& g, const Real& stretch) {
    return affine_overlap(g.contact_distance, g.initial_distance, stretch, g.cosine);
}

// u(λb) − u(λa) with s = s(λ, c) at both ends, written without cancellation:
// asinh x − asinh y = asinh(x√(1+y²) − y√(1+x²)) and λb sa − λa sb = b²(λb² − λa²)/(λb sa + λa sb).
// Over one scan interval the argument is ~cΔλ ≤ 0.01, where four terms of the series are exact to
// rounding (the next is 35x⁹/1152 ≤ 3e-18 x) and cost a fifth of std::asinh.
template <class Real>
inline Real tangential_displacement_change(const BasicCohortGeometry<Real>& g, const Real& stretch_a,
                                           const Real& factor_a, const Real& stretch_b, const Real& factor_b) {
    using std::abs;
    const Real denominator = stretch_b * factor_a + stretch_a * factor_b;
    const Real x = g.cosine * (stretch_b - stretch_a) * (stretch_b + stretch_a) / denominator;
    const Real x2 = x * x;
    const MaskOf<Real> series = abs(x) < 0.01;
    Real asinh = x * (1.0 - x2 * (1.0 / 6.0 - x2 * (3.0 / 40.0 - x2 * (5.0 / 112.0))));
    if (!all(series)) {
        if constexpr (std::is_same_v<Real, double>) asinh = std::asinh(x);
        else
            for (std::size_t l = 0; l < width_of<Real>; ++l)
                if (!series[l]) asinh[l] = std::asinh(x[l]);
    }
    return select(denominator > 0.0, g.initial_distance * g.sine * asinh, Real(0.0));
}

// tan θ of the pair at overlap δ: s = (D − δ)/r, λ² = 1 − (1 − s²)/c², with 1 − s = (r − D + δ)/r.
template <class Real>
inline Real tangent_at_overlap(const BasicCohortGeometry<Real>& g, const Real& overlap) {
    using std::sqrt;
    const Real one_minus_s = (g.initial_gap + overlap) * g.inverse_distance;
    const Real stretch2 = 1.0 - one_minus_s * (2.0 - one_minus_s) * g.inverse_cosine2;
    return g.initial_tangent / sqrt(max_of(stretch2, Real(std::numeric_limits<double>::min())));
}

namespace detail {
// Gauss–Legendre on [−1, 1], the positive half of the nodes: 6 points (exact for degree 11) and 3.
inline constexpr double gl6_node[3] = {0.2386191860831969086305017, 0.6612093864662645136613996,
                                       0.9324695142031520278123016};
inline constexpr double gl6_weight[3] = {0.4679139345726910473898703, 0.3607615730481386075698335,
                                         0.1713244923791703450402961};
inline constexpr double gl3_node = 0.7745966692414833770358531, gl3_weight = 5.0 / 9.0, gl3_centre_weight = 8.0 / 9.0;

// The integrand at the two nodes mid ∓ offset of a symmetric pair, and their sum in that order.
// One cohort takes both nodes in one packed SSE2 root and division (IEEE: the same doubles as
// tangent_at_overlap at each node); lanes take them one after the other.
template <class Real>
inline Real symmetric_pair(const BasicCohortGeometry<Real>& g, const Real& touching, const Real& mid,
                           const Real& offset) {
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Real, double>) {
        const __m128d w = _mm_set_pd(mid + offset, mid - offset);  // lanes: [0] mid − offset, [1] mid + offset
        const __m128d w2 = _mm_mul_pd(w, w);
        const __m128d one_minus_s =
            _mm_mul_pd(_mm_add_pd(_mm_set1_pd(g.initial_gap), _mm_add_pd(_mm_set1_pd(touching), w2)),
                       _mm_set1_pd(g.inverse_distance));
        const __m128d stretch2 =
            _mm_sub_pd(_mm_set1_pd(1.0), _mm_mul_pd(_mm_mul_pd(one_minus_s, _mm_sub_pd(_mm_set1_pd(2.0), one_minus_s)),
                                                    _mm_set1_pd(g.inverse_cosine2)));
        // std::max(x, m) = m > x ? m : x, as _mm_max_pd(m, x) (a NaN x comes through in both).
        const __m128d floor = _mm_max_pd(_mm_set1_pd(std::numeric_limits<double>::min()), stretch2);
        const __m128d f = _mm_mul_pd(w2, _mm_div_pd(_mm_set1_pd(g.initial_tangent), _mm_sqrt_pd(floor)));
        return _mm_cvtsd_f64(f) + _mm_cvtsd_f64(_mm_unpackhi_pd(f, f));
    }
#endif
    auto f = [&](const Real& w) { return w * w * tangent_at_overlap(g, touching + w * w); };
    return f(mid - offset) + f(mid + offset);
}

// √max(0, x − touching) of both ends (std::max(0, v) = 0 < v ? v : 0: a NaN gives 0); one cohort in
// one packed root.
template <class Real>
inline std::pair<Real, Real> roots_above(const Real& touching, const Real& from, const Real& to) {
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Real, double>) {
        const __m128d w = _mm_sqrt_pd(_mm_max_pd(_mm_set_pd(to - touching, from - touching), _mm_setzero_pd()));
        return {_mm_cvtsd_f64(w), _mm_cvtsd_f64(_mm_unpackhi_pd(w, w))};
    }
#endif
    using std::sqrt;
    return {sqrt(max_of(Real(0.0), from - touching)), sqrt(max_of(Real(0.0), to - touching))};
}

// ∫ kt tan θ dδ from δ1 to δ2 on one contact-radius form a = √(radius (δ − δ0)), in w = √(δ − δ0);
// `root_radius` = √radius.
// The integrand w² tan θ(δ0 + w²) is analytic in w out to |w| ~ √(r c² λ²/2), far beyond one panel:
// 6 points reach rounding (≤ 6e-13 of the increment, test_stick_integral); 3 points on panels at least
// sixteen widths from first touch, where the relative variation of tan θ across a panel is small
// (≤ 1e-12 measured), halve the cost for the cohorts that stick for many intervals. Lanes take each
// rule only if one of them needs it; `evaluations` counts the integrand's evaluations lane by lane.
template <class Real>
[[gnu::always_inline]] inline Real stick_piece(const BasicCohortGeometry<Real>& g, const Real& stiffness_per_radius, const Real& root_radius,
                        const Real& touching, const Real& from, const Real& to, int panels, long& evaluations) {
    using Mask = MaskOf<Real>;
    const auto [w1, w2] = roots_above(touching, from, to);
    const Mask rising = w2 > w1;
    if (!any(rising)) return Real(0.0);
    // One panel is the common case (a scan interval): no division on the path to every node.
    const Real h = panels == 1 ? w2 - w1 : (w2 - w1) / panels, half = 0.5 * h;
    Real sum = 0.0;
    for (int p = 0; p < panels; ++p) {
        const Real mid = w1 + (p + 0.5) * h;
        const Mask three = mid - half >= 16.0 * h;
        Real with_three = sum, with_six = sum;
        if (any(three && rising)) {
            with_three += gl3_centre_weight * (mid * mid * tangent_at_overlap(g, touching + mid * mid)) +
                          gl3_weight * symmetric_pair(g, touching, mid, half * gl3_node);
            evaluations += 3 * count(three && rising);
        }
        if (any(!three && rising)) {
            for (int i = 0; i < 3; ++i) with_six += gl6_weight[i] * symmetric_pair(g, touching, mid, half * gl6_node[i]);
            evaluations += 6 * count(!three && rising);
        }
        sum = select(three, with_three, with_six);
    }
    return select(rising, 2.0 * stiffness_per_radius * root_radius * half * sum, Real(0.0));
}
}  // namespace detail

// Panels of the loading quadrature for a stretch span: tan θ varies on the scale δ ~ r c² λ²/2, so
// Δδ/scale ≈ 2Δλ/λ per panel; at Δλ ≤ 0.005 the 6-point rule is at rounding (tested).
inline int stick_panels(double stretch_span) { return 1 + static_cast<int>(std::abs(stretch_span) / 0.005); }

// √ of the radii of the contact-radius forms a loading phase passes through: constant along the phase,
// so a caller that evaluates many increments (the cohort-wise march) takes them once.
struct BranchRoots {
    double reloading = 0.0;  // √Rp of the history's unloading branch
    double plastic = 0.0;    // √R* (the plastic line, as the elastic branch)
    double cap = 0.0;        // √Rp of the cap branch
};

inline BranchRoots branch_roots(const contact::NormalLaw& law, const contact::UnloadingBranch& cap,
                                const contact::NormalHistory& history) {
    return {std::sqrt(history.branch.unloading_radius), std::sqrt(law.effective_radius), std::sqrt(cap.unloading_radius)};
}

// Loading stick increment T(δb) − T(δa) = ∫ kt tan θ dδ for δa ≤ δb, along the branches the shared
// normal law takes from `history` (the history at the phase start): the unloading branch of δm up to
// δm (reloading), the plastic line (a = √(R*δ), as the elastic branch) up to δe, the cap branch beyond
// (`cap` = contact::cap_branch(law), which the pair type keeps). `roots` = branch_roots(law, cap, history).
inline double loading_stick_increment(const CohortGeometry& g, const contact::NormalLaw& law,
                                      const contact::UnloadingBranch& cap, const contact::NormalHistory& history,
                                      const BranchRoots& roots, double stiffness_per_radius,
                                      double from, double to, int panels, long& evaluations) {
    double total = 0.0, at = from;
    if (history.max_overlap > law.yield_overlap) {
        const double end = history.max_overlap < law.max_plastic_overlap ? history.max_overlap
                                                                         : std::numeric_limits<double>::infinity();
        if (at < end) {
            const double upto = std::min(to, end);
            total += detail::stick_piece(g, stiffness_per_radius, roots.reloading, history.branch.plastic_overlap, at,
                                         upto, panels, evaluations);
            at = upto;
        }
    }
    if (at < to && at < law.max_plastic_overlap) {
        const double upto = std::min(to, law.max_plastic_overlap);
        total += detail::stick_piece(g, stiffness_per_radius, roots.plastic, 0.0, at, upto, panels, evaluations);
        at = upto;
    }
    if (at < to)
        total += detail::stick_piece(g, stiffness_per_radius, roots.cap, cap.plastic_overlap, at, to, panels, evaluations);
    return total;
}

// The contact-radius forms of a pack's loading increments, one cohort per lane, as
// loading_stick_increment takes them: the history's unloading branch below `reloading_end` (δm, or ∞
// past a capped history; −∞ for a history that never yielded), the plastic line below `cap_start` (δe),
// the cap branch beyond; `*_root` the √ of each form's radius, `*_touching` its δ0.
struct LaneBranches {
    Lanes reloading_end, reloading_root, reloading_touching;
    Lanes cap_start, plastic_root, cap_root, cap_touching;
};

// loading_stick_increment for a pack: a lane whose span stays on one form takes that piece in lanes
// (added to 0, as there: the same doubles); a lane that crosses δm or δe on the way (a few per phase)
// takes `scalar(l)`, the function above for its cohort.
template <class ScalarIncrement>
[[gnu::always_inline]] inline Lanes loading_stick_increment(const BasicCohortGeometry<Lanes>& g, const LaneBranches& b,
                                     const Lanes& stiffness_per_radius, const Lanes& from, const Lanes& to, int panels,
                                     long& evaluations, ScalarIncrement&& scalar) {
    const LaneMask on_reloading = from < b.reloading_end;
    const LaneMask on_plastic = !on_reloading && from < b.cap_start;
    const Lanes end = select(on_reloading, b.reloading_end,
                             select(on_plastic, b.cap_start, Lanes(std::numeric_limits<double>::infinity())));
    const LaneMask crossing = end < to;
    const Lanes root = select(on_reloading, b.reloading_root, select(on_plastic, b.plastic_root, b.cap_root));
    const Lanes touching = select(on_reloading, b.reloading_touching, select(on_plastic, Lanes(0.0), b.cap_touching));
    Lanes total = Lanes(0.0) + detail::stick_piece(g, stiffness_per_radius, root, touching, from,
                                                   select(crossing, from, to), panels, evaluations);
    if (any(crossing))
        for (std::size_t l = 0; l < lane_count; ++l)
            if (crossing[l]) total[l] = scalar(l);
    return total;
}

}  // namespace granpress::medium
