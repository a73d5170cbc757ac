#pragma once
// Exact affine die kinematics (DESIGN 1.6): axial stretch λ = H/H0, no lateral strain. A pair at
// initial centre distance r and initial orientation cosine c = cos θ0 to the punch axis is at
// distance r·s(λ, c) with s = √(1 − (1 − λ²) c²). Pure inline functions, no state.
#include <algorithm>
#include <cmath>
#include <limits>

namespace granpress::medium {

// s(λ, c): ratio of current to initial centre distance of a pair under uniaxial stretch λ.
// `Real`: double for one pair, Lanes for one pair per lane (core/lanes.hpp), here and below: each
// lane computes the scalar function's operations in its order, so the same doubles.
template <class Real>
inline Real stretch_factor(const Real& stretch, const Real& orientation_cosine) {
    using std::sqrt;
    const Real c2 = orientation_cosine * orientation_cosine;
    return sqrt(1.0 - (1.0 - stretch * stretch) * c2);
}

// ds/dλ = λc²/s: how fast the pair closes as the punch moves.
template <class Real>
inline Real stretch_factor_rate(const Real& stretch, const Real& orientation_cosine, const Real& s) {
    return stretch * orientation_cosine * orientation_cosine / s;
}

// Current orientation: cos θ = λc/s, sin θ = √(1 − c²)/s (since s² − λ²c² = 1 − c²).
template <class Real>
inline Real current_cosine(const Real& stretch, const Real& orientation_cosine, const Real& s) {
    return stretch * orientation_cosine / s;
}
// b = sin θ0 = √(1 − c²): a constant of the cohort, which the cohort-wise path keeps.
inline double orientation_sine(double orientation_cosine) {
    return std::sqrt(std::max(0.0, 1.0 - orientation_cosine * orientation_cosine));
}
template <class Real>
inline Real current_sine(const Real& orientation_sine, const Real& s) { return orientation_sine / s; }

// 1 − s(λ, c) = (1 − λ²)c²/(1 + s): the part of a pair's initial distance that the die has closed.
template <class Real>
inline Real closed_fraction(const Real& stretch, const Real& orientation_cosine, const Real& s) {
    return (1.0 - stretch) * (1.0 + stretch) * (orientation_cosine * orientation_cosine) / (1.0 + s);
}
// Overlap of a pair whose radii sum to `contact_distance` (2R monodisperse), δ = (Ra + Rb) − r s,
// written without cancellation through 1 − s = (1 − λ²)c²/(1 + s): a near-lateral pair (c ≈ 1e-3)
// overlaps by ~1e-7 of its size, where the plain difference keeps half the digits. `s` = s(λ, c).
template <class Real>
inline Real affine_overlap(const Real& contact_distance, const Real& initial_distance, const Real& stretch,
                           const Real& orientation_cosine, const Real& s) {
    return initial_distance * closed_fraction(stretch, orientation_cosine, s) - (initial_distance - contact_distance);
}
template <class Real>
inline Real affine_overlap(const Real& contact_distance, const Real& initial_distance, const Real& stretch,
                           const Real& orientation_cosine) {
    return affine_overlap(contact_distance, initial_distance, stretch, orientation_cosine,
                          stretch_factor(stretch, orientation_cosine));
}

// The stretch at which a pair reaches overlap δ*: λ² = 1 − [1 − ((2R − δ*)/r)²]/c² (DESIGN 1.6).
// Returns NaN when the pair never reaches δ* under compression (λ > 0); λ > 1 means it is already
// past δ* in the initial bed. Used for onset (δ* = 0 or δp), yield (δy) and cap (δe) breakpoints.
inline double stretch_at_overlap(double contact_distance, double initial_distance, double orientation_cosine,
                                 double target_overlap) {
    const double q = (contact_distance - target_overlap) / initial_distance;
    const double c2 = orientation_cosine * orientation_cosine;
    if (c2 <= 0.0) return std::numeric_limits<double>::quiet_NaN();  // lateral pairs never close
    const double lambda2 = 1.0 - (1.0 - q * q) / c2;
    if (!(lambda2 > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(lambda2);
}

}  // namespace granpress::medium
