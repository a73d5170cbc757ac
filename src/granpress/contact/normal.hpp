#pragma once
// Normal force: Hertz, Thornton–Ning truncated Hertz (seed eqs. 1–5) and the capped law with the
// maximal plastic overlap δe (seed §2.2, DESIGN 1.2–1.3). Stateless: the history goes in and the
// updated history comes out. No allocation, no I/O, no virtual call.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "granpress/contact/pair.hpp"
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
struct UnloadingBranch {
    double unloading_radius = 0.0;  // Rp
    double plastic_overlap = 0.0;   // δp: the overlap at which the deformed surfaces just touch
};

// Per-contact history of the normal law: the largest overlap reached and its unloading branch.
struct NormalHistory {
    double max_overlap = 0.0;  // δm
    UnloadingBranch branch;    // valid once max_overlap > yield overlap
};

struct NormalLaw {
    double effective_modulus = 0.0;  // E*
    double effective_radius = 0.0;   // R*
    double hertz_coefficient = 0.0;  // (4/3) E* √R*
    double yield_overlap = std::numeric_limits<double>::infinity();        // δy (∞: Hertz)
    double yield_force = 0.0;        // Fy
    double plastic_stiffness = 0.0;  // π Py R*, slope of the plastic line
    double max_plastic_overlap = std::numeric_limits<double>::infinity();  // δe (∞: no cap)
};

struct NormalState {
    double force = 0.0;           // N, ≥ 0
    double stiffness = 0.0;       // dF/dδ along the current branch (the plastic slope when yielding)
    double contact_radius = 0.0;  // a of the current branch; the elastic stiffness is 2E*a
    Regime regime = Regime::separated;
    NormalHistory history;
};

// Unloading branch from δm on the plastic line, by the identities of DESIGN 1.2 with x = δm/δy:
// Rp = R* 2x^{3/2}/(3x−1), δm − δp = δy (3x−1)/(2√x). No cube roots needed.
inline UnloadingBranch unloading_branch(const NormalLaw& law, double max_overlap) {
    const double x = max_overlap / law.yield_overlap;
    const double sqrt_x = std::sqrt(x);
    return {law.effective_radius * 2.0 * x * sqrt_x / (3.0 * x - 1.0),
            max_overlap - law.yield_overlap * (3.0 * x - 1.0) / (2.0 * sqrt_x)};
}

inline NormalLaw make_normal_law(const PairProperties& pair, NormalModel model) {
    NormalLaw law;
    law.effective_modulus = pair.effective_modulus;
    law.effective_radius = pair.effective_radius;
    law.hertz_coefficient = (4.0 / 3.0) * pair.effective_modulus * std::sqrt(pair.effective_radius);
    if (model == NormalModel::hertz) return law;
    const double ratio = std::numbers::pi * pair.yield_pressure / (2.0 * pair.effective_modulus);
    law.yield_overlap = ratio * ratio * pair.effective_radius;  // seed eq. 2
    law.yield_force = law.hertz_coefficient * law.yield_overlap * std::sqrt(law.yield_overlap);
    law.plastic_stiffness = std::numbers::pi * pair.yield_pressure * pair.effective_radius;  // seed eq. 3
    if (model == NormalModel::thornton_ning_capped)  // δe ≤ δy: δe = δy, plain Hertz (DESIGN 1.3)
        law.max_plastic_overlap =
            pair.max_plastic_overlap > law.yield_overlap ? pair.max_plastic_overlap : law.yield_overlap;
    return law;
}

// The branch evaluated at δe, on which a contact loads past the cap (seed §2.2); with δe = δy the
// Hertz branch itself. Made where it is needed, not by make_normal_law: the DEM engine makes a law
// per contact and step, and only a contact loading past δe uses it (three divisions and a root).
inline UnloadingBranch cap_branch(const NormalLaw& law) {
    if (law.max_plastic_overlap > law.yield_overlap) return unloading_branch(law, law.max_plastic_overlap);
    return {law.effective_radius, 0.0};
}

namespace detail {
inline NormalState on_branch(const NormalLaw& law, const UnloadingBranch& b, double overlap, Regime regime,
                             const NormalHistory& history) {
    const double stretch = overlap - b.plastic_overlap;
    if (stretch <= 0.0) return {0.0, 0.0, 0.0, Regime::separated, history};
    const double a = std::sqrt(b.unloading_radius * stretch);
    const double stiffness = 2.0 * law.effective_modulus * a;
    return {(2.0 / 3.0) * stiffness * stretch, stiffness, a, regime, history};  // seed eq. 4
}

// `cap()` gives cap_branch(law): made on the way past δe only, or kept by the caller. With
// `update_history` false the history comes back as given: the same force, stiffness, contact radius
// and regime, without the new unloading branch on the plastic line (three divisions and a root).
template <bool update_history = true, class CapBranch>
inline NormalState evaluate_normal(const NormalLaw& law, double overlap, const NormalHistory& history, CapBranch&& cap) {
    NormalHistory h = history;
    const bool loading = overlap > h.max_overlap;  // virgin loading, or reloading past δm
    const double reached = loading ? overlap : h.max_overlap;
    if constexpr (update_history) h.max_overlap = reached;
    // Never past δy: the Hertz branch, loading or not (seed eq. 1). Decided before the direction,
    // which in a ringing bed is a coin toss; a law that never yields (Hertz) then never branches on it.
    if (reached <= law.yield_overlap) {
        if (overlap <= 0.0) return {0.0, 0.0, 0.0, Regime::separated, h};
        const double a = std::sqrt(law.effective_radius * overlap);
        const double stiffness = 2.0 * law.effective_modulus * a;
        return {(2.0 / 3.0) * stiffness * overlap, stiffness, a, Regime::elastic, h};
    }
    if (loading) {
        if (overlap <= law.max_plastic_overlap) {  // seed eq. 3
            if constexpr (update_history) h.branch = unloading_branch(law, overlap);
            return {law.yield_force + law.plastic_stiffness * (overlap - law.yield_overlap),
                    law.plastic_stiffness, std::sqrt(law.effective_radius * overlap), Regime::plastic, h};
        }
        const UnloadingBranch capped = cap();  // past δe: the unloading law of δe for loading too (seed §2.2)
        if constexpr (update_history) h.branch = capped;
        return detail::on_branch(law, capped, overlap, Regime::capped, h);
    }
    const Regime regime = h.max_overlap >= law.max_plastic_overlap ? Regime::capped : Regime::unloading;
    return detail::on_branch(law, h.branch, overlap, regime, h);
}
}  // namespace detail

inline NormalState evaluate_normal(const NormalLaw& law, double overlap, const NormalHistory& history) {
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
    case Regime::elastic: {  // seed eq. 1, as in evaluate_normal
        const double a = std::sqrt(law.effective_radius * overlap);
        const double stiffness = 2.0 * law.effective_modulus * a;
        return (2.0 / 3.0) * stiffness * overlap;
    }
    case Regime::plastic: return law.yield_force + law.plastic_stiffness * (overlap - law.yield_overlap);  // seed eq. 3
    case Regime::unloading:
    case Regime::capped: return detail::on_branch(law, history.branch, overlap, regime, history).force;
    case Regime::separated: return 0.0;
    }
    return 0.0;
}

// The overlap at which the deformed surfaces touch (0 for a contact that never yielded).
inline double touching_overlap(const NormalLaw& law, const NormalHistory& h) {
    return h.max_overlap > law.yield_overlap ? h.branch.plastic_overlap : 0.0;
}

// A separated contact forgets its history once its surfaces are apart by more than g_hist
// (DESIGN 1.2): a physical distance, never the neighbour-list skin.
inline bool history_expired(const NormalLaw& law, const NormalHistory& h, double overlap, double history_gap) {
    return overlap < touching_overlap(law, h) - history_gap;
}

}  // namespace granpress::contact
