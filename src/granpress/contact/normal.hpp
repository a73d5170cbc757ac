#pragma once
// Normal force: Hertz, Thornton–Ning truncated Hertz (seed eqs. 1–5) and the capped law with the
// maximal plastic overlap δe (seed §2.2, DESIGN 1.2–1.3). Stateless: the history goes in and the
// updated history comes out. No allocation, no I/O, no virtual call.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>

#include "granpress/contact/pair.hpp"
#include "granpress/core/lanes.hpp"
#include "granpress/material/material.hpp"

namespace granpress::contact {

enum class Regime : std::uint8_t { elastic, plastic, unloading, capped, separated };

inline constexpr const char* regime_name(Regime r) {
    switch (r) {
    case Regime::elastic: return "elastic";
    case Regime::plastic: return "plastic";
    case Regime::unloading: return "unloading";
    case Regime::capped: return "capped";
    case Regime::separated: return "separated";
    }
    return "?";
}

// Unloading branch F = (4/3) E* √Rp (δ − δp)^{3/2} of a contact loaded plastically to δm.
// `Real`: double for one contact, Lanes for one contact per lane (core/lanes.hpp), here and below.
template <class Real>
struct BasicUnloadingBranch {
    Real unloading_radius = 0.0;  // Rp
    Real plastic_overlap = 0.0;   // δp: the overlap at which the deformed surfaces just touch
};
using UnloadingBranch = BasicUnloadingBranch<double>;

using granpress::select;  // not hidden by the overload below
template <class Mask, class Real>
[[gnu::always_inline]] inline BasicUnloadingBranch<Real> select(const Mask& take_first,
                                                                const BasicUnloadingBranch<Real>& first,
                                                                const BasicUnloadingBranch<Real>& second) {
    return {select(take_first, first.unloading_radius, second.unloading_radius),
            select(take_first, first.plastic_overlap, second.plastic_overlap)};
}

// Per-contact history of the normal law: the largest overlap reached and its unloading branch.
template <class Real>
struct BasicNormalHistory {
    Real max_overlap = 0.0;               // δm
    BasicUnloadingBranch<Real> branch;    // valid once max_overlap > yield overlap
};
using NormalHistory = BasicNormalHistory<double>;

template <class Real>
struct BasicNormalLaw {
    Real effective_modulus = 0.0;  // E*
    Real effective_radius = 0.0;   // R*
    Real hertz_coefficient = 0.0;  // (4/3) E* √R*
    Real yield_overlap = std::numeric_limits<double>::infinity();        // δy (∞: Hertz)
    Real yield_force = 0.0;        // Fy
    Real plastic_stiffness = 0.0;  // π Py R*, slope of the plastic line
    Real max_plastic_overlap = std::numeric_limits<double>::infinity();  // δe (∞: no cap)
};
using NormalLaw = BasicNormalLaw<double>;

// The regime of one contact, or of each lane (its Regime's value as a double).
template <class Real>
using RegimeOf = std::conditional_t<std::is_same_v<Real, double>, Regime, Real>;

template <class Real>
[[gnu::always_inline]] inline RegimeOf<Real> regime_value(Regime r) {
    if constexpr (std::is_same_v<Real, double>) return r;
    else return Real(static_cast<double>(r));
}

template <class Real>
[[gnu::always_inline]] inline Regime regime_in_lane(const RegimeOf<Real>& r, std::size_t l) {
    if constexpr (std::is_same_v<Real, double>) return r;
    else return static_cast<Regime>(static_cast<int>(r[l]));
}

template <class Real>
struct BasicNormalState {
    Real force = 0.0;           // N, ≥ 0
    Real stiffness = 0.0;       // dF/dδ along the current branch (the plastic slope when yielding)
    Real contact_radius = 0.0;  // a of the current branch; the elastic stiffness is 2E*a
    RegimeOf<Real> regime = regime_value<Real>(Regime::separated);
    BasicNormalHistory<Real> history;
};
using NormalState = BasicNormalState<double>;

// Unloading branch from δm on the plastic line, by the identities of DESIGN 1.2 with x = δm/δy:
// Rp = R* 2x^{3/2}/(3x−1), δm − δp = δy (3x−1)/(2√x). No cube roots needed.
template <class Real>
[[gnu::always_inline]] inline BasicUnloadingBranch<Real> unloading_branch(
    const BasicNormalLaw<Real>& law, const std::type_identity_t<Real>& max_overlap) {
    using std::sqrt;
    const Real x = max_overlap / law.yield_overlap;
    const Real sqrt_x = sqrt(x);
    return {law.effective_radius * 2.0 * x * sqrt_x / (3.0 * x - 1.0),
            max_overlap - law.yield_overlap * (3.0 * x - 1.0) / (2.0 * sqrt_x)};
}

template <class Real>
[[gnu::always_inline]] inline BasicNormalLaw<Real> make_normal_law(const BasicPairProperties<Real>& pair, NormalModel model) {
    using std::sqrt;
    BasicNormalLaw<Real> law;
    law.effective_modulus = pair.effective_modulus;
    law.effective_radius = pair.effective_radius;
    law.hertz_coefficient = (4.0 / 3.0) * pair.effective_modulus * sqrt(pair.effective_radius);
    if (model == NormalModel::hertz) return law;
    const Real ratio = std::numbers::pi * pair.yield_pressure / (2.0 * pair.effective_modulus);
    law.yield_overlap = ratio * ratio * pair.effective_radius;  // seed eq. 2
    law.yield_force = law.hertz_coefficient * law.yield_overlap * sqrt(law.yield_overlap);
    law.plastic_stiffness = std::numbers::pi * pair.yield_pressure * pair.effective_radius;  // seed eq. 3
    if (model == NormalModel::thornton_ning_capped)  // δe ≤ δy: δe = δy, plain Hertz (DESIGN 1.3)
        law.max_plastic_overlap =
            select(pair.max_plastic_overlap > law.yield_overlap, pair.max_plastic_overlap, law.yield_overlap);
    return law;
}

// The branch evaluated at δe, on which a contact loads past the cap (seed §2.2); with δe = δy the
// Hertz branch itself. Made where it is needed, not by make_normal_law: the DEM engine makes a law
// per contact and step, and only a contact loading past δe uses it (three divisions and a root).
template <class Real>
[[gnu::always_inline]] inline BasicUnloadingBranch<Real> cap_branch(const BasicNormalLaw<Real>& law) {
    const MaskOf<Real> beyond_yield = law.max_plastic_overlap > law.yield_overlap;
    BasicUnloadingBranch<Real> branch{law.effective_radius, Real(0.0)};
    if (any(beyond_yield)) branch = select(beyond_yield, unloading_branch(law, law.max_plastic_overlap), branch);
    return branch;
}

namespace detail {
// The point at overlap δ on a branch F = (4/3) E* √Rp (δ − δp)^{3/2} (seed eqs. 1 and 4): not a
// contact for stretch δ − δp ≤ 0, where the root is not taken by the callers' results.
template <class Real>
struct BranchPoint {
    Real stretch, contact_radius, stiffness, force;
};
template <class Real>
[[gnu::always_inline]] inline BranchPoint<Real> branch_point(const BasicNormalLaw<Real>& law,
                                                             const BasicUnloadingBranch<Real>& b, const Real& overlap) {
    using std::sqrt;
    const Real stretch = overlap - b.plastic_overlap;
    const Real contact_radius = sqrt(b.unloading_radius * stretch);
    const Real stiffness = 2.0 * law.effective_modulus * contact_radius;
    return {stretch, contact_radius, stiffness, (2.0 / 3.0) * stiffness * stretch};
}

// `cap()` gives cap_branch(law): made on the way past δe only, or kept by the caller. With
// `update_history` false the history comes back as given: the same force, stiffness, contact radius
// and regime, without the new unloading branch on the plastic line (three divisions and a root).
// Every regime but the plastic line is a point on a branch F = (4/3) E* √Rp (δ − δp)^{3/2}: Hertz's
// {R*, 0} until δy, the unloading branch of δm after it, the cap's past δe. The plastic line has
// Hertz's contact radius √(R* δ). So one root serves every lane, whatever its regime.
template <bool update_history = true, class Real, class CapBranch>
[[gnu::always_inline]] inline BasicNormalState<Real> evaluate_normal(const BasicNormalLaw<Real>& law,
                                                                     const Real& overlap,
                                                                     const BasicNormalHistory<Real>& history,
                                                                     CapBranch&& cap) {
    using Mask = MaskOf<Real>;
    BasicNormalHistory<Real> h = history;
    const Mask loading = overlap > h.max_overlap;  // virgin loading, or reloading past δm
    const Real reached = select(loading, overlap, h.max_overlap);
    if constexpr (update_history) h.max_overlap = reached;
    // Never past δy: the Hertz branch, loading or not (seed eq. 1). Decided before the direction,
    // which in a ringing bed is a coin toss.
    const Mask yielded = !(reached <= law.yield_overlap);
    const Mask below_cap = overlap <= law.max_plastic_overlap;
    const Mask plastic = yielded && loading && below_cap;    // seed eq. 3
    const Mask past_cap = yielded && loading && !below_cap;  // the unloading law of δe for loading too (seed §2.2)
    BasicUnloadingBranch<Real> branch =
        select(yielded && !plastic, h.branch, BasicUnloadingBranch<Real>{law.effective_radius, Real(0.0)});
    if (any(past_cap)) {
        branch = select(past_cap, BasicUnloadingBranch<Real>(cap()), branch);
        if constexpr (update_history) h.branch = select(past_cap, branch, h.branch);
    }
    if constexpr (update_history) {
        if (any(plastic)) h.branch = select(plastic, unloading_branch(law, overlap), h.branch);
    }
    const BranchPoint<Real> point = branch_point(law, branch, overlap);
    Real contact_radius = point.contact_radius, stiffness = point.stiffness, force = point.force;
    RegimeOf<Real> regime = select(!yielded, regime_value<Real>(Regime::elastic),
                                   select(reached >= law.max_plastic_overlap, regime_value<Real>(Regime::capped),
                                          regime_value<Real>(Regime::unloading)));
    if (any(plastic)) {
        force = select(plastic, law.yield_force + law.plastic_stiffness * (overlap - law.yield_overlap), force);
        stiffness = select(plastic, law.plastic_stiffness, stiffness);
        regime = select(plastic, regime_value<Real>(Regime::plastic), regime);
    }
    const Mask apart = point.stretch <= 0.0;  // never on the plastic line, which lies beyond δy
    if (any(apart)) {
        force = select(apart, Real(0.0), force);
        stiffness = select(apart, Real(0.0), stiffness);
        contact_radius = select(apart, Real(0.0), contact_radius);
        regime = select(apart, regime_value<Real>(Regime::separated), regime);
    }
    return {force, stiffness, contact_radius, regime, h};
}

}  // namespace detail

template <class Real>
[[gnu::always_inline]] inline BasicNormalState<Real> evaluate_normal(const BasicNormalLaw<Real>& law,
                                                                     const std::type_identity_t<Real>& overlap,
                                                                     const BasicNormalHistory<Real>& history) {
    return detail::evaluate_normal(law, overlap, history, [&law] { return cap_branch(law); });
}
// The same doubles, with cap_branch(law) made once by the caller (the medium's pair types keep it:
// they evaluate one law at every cohort and node).
inline NormalState evaluate_normal(const NormalLaw& law, const UnloadingBranch& cap, double overlap,
                                   const NormalHistory& history) {
    return detail::evaluate_normal(law, overlap, history, [&cap] { return cap; });
}
// The same force, stiffness, contact radius and regime, with `history` returned as given: for a
// caller that keeps the history itself. The medium evaluates each cohort many times along a phase
// from the history of its start (δ is monotone in λ within a phase) and updates it only there.
inline NormalState evaluate_normal_given_history(const NormalLaw& law, const UnloadingBranch& cap, double overlap,
                                                 const NormalHistory& history) {
    return detail::evaluate_normal<false>(law, overlap, history, [&cap] { return cap; });
}

// The force of the point that evaluate_normal returned (its overlap, updated history and regime),
// without deciding the branch again: the same doubles as that NormalState::force (tested bit for
// bit), for outputs computed after the step from what the engine keeps.
inline double normal_force_of(const NormalLaw& law, double overlap, const NormalHistory& history, Regime regime) {
    switch (regime) {
    case Regime::elastic: return detail::branch_point(law, UnloadingBranch{law.effective_radius, 0.0}, overlap).force;
    case Regime::plastic: return law.yield_force + law.plastic_stiffness * (overlap - law.yield_overlap);  // seed eq. 3
    case Regime::unloading:
    case Regime::capped: {
        const detail::BranchPoint<double> point = detail::branch_point(law, history.branch, overlap);
        return point.stretch <= 0.0 ? 0.0 : point.force;
    }
    case Regime::separated: return 0.0;
    }
    return 0.0;
}

// The overlap at which the deformed surfaces touch (0 for a contact that never yielded).
template <class Real>
[[gnu::always_inline]] inline Real touching_overlap(const BasicNormalLaw<Real>& law,
                                                    const BasicNormalHistory<Real>& h) {
    return select(h.max_overlap > law.yield_overlap, h.branch.plastic_overlap, Real(0.0));
}

// A separated contact forgets its history once its surfaces are apart by more than g_hist
// (DESIGN 1.2): a physical distance, never the neighbour-list skin.
template <class Real>
[[gnu::always_inline]] inline MaskOf<Real> history_expired(const BasicNormalLaw<Real>& law,
                                                           const BasicNormalHistory<Real>& h,
                                                           const std::type_identity_t<Real>& overlap,
                                                           const std::type_identity_t<Real>& history_gap) {
    return overlap < touching_overlap(law, h) - history_gap;
}

}  // namespace granpress::contact
