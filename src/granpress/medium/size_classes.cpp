#include "granpress/medium/size_classes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "granpress/contact/pair.hpp"
#include "granpress/core/error.hpp"
#include "granpress/core/weighted_gauss.hpp"

namespace granpress::medium {

ClassSet make_class_set(const std::vector<SizeClass>& classes) {
    if (classes.empty()) throw InputError("size distribution gives no classes");
    ClassSet set;
    set.classes = classes;
    set.component.assign(classes.size(), 0);
    double number_total = 0.0, surface_total = 0.0;
    for (const auto& c : classes) {
        const double r = 0.5 * c.diameter;
        set.number_fraction.push_back(c.volume_fraction / (r * r * r));  // volume fraction → number
        number_total += set.number_fraction.back();
    }
    for (std::size_t i = 0; i < classes.size(); ++i) {
        set.number_fraction[i] /= number_total;
        const double r = 0.5 * classes[i].diameter;
        set.surface_share.push_back(set.number_fraction[i] * r * r);
        surface_total += set.surface_share.back();
        set.mean_particle_volume += set.number_fraction[i] * (4.0 / 3.0) * std::numbers::pi * r * r * r;
    }
    for (auto& s : set.surface_share) s /= surface_total;
    return set;
}

namespace {

PairType pair_type(const Formulation& formulation, NormalModel model, int component_a, double diameter_a,
                   int component_b, double diameter_b, double share) {
    PairType p;
    p.class_a = component_a;
    p.class_b = component_b;
    p.radius_a = 0.5 * diameter_a;
    p.radius_b = 0.5 * diameter_b;
    p.contact_distance = p.radius_a + p.radius_b;
    p.share = share;
    const Material& a = formulation.components[static_cast<std::size_t>(component_a)].material;
    const Material& b = formulation.components[static_cast<std::size_t>(component_b)].material;
    const auto pair = contact::particle_pair(a, p.radius_a, b, p.radius_b);
    p.law = contact::make_contact_law(pair, model, a.rolling);
    p.cap_branch = contact::cap_branch(p.law.normal);
    // On every Hertz-type branch (elastic, unloading, capped) kn = 2E*a and kt = (16/3)G*a.
    p.elastic_stiffness_ratio = 2.0 * pair.effective_modulus / p.law.tangential.stiffness_per_radius;
    // Fn/kt = (2/3)(kn/kt)(δ − δp) on those branches (seed eqs. 4 and 6).
    p.limit_per_stiffness = (2.0 / 3.0) * p.elastic_stiffness_ratio;
    return p;
}

// One component's sizes as the surface rule sees them: its surface density on the sieve range.
struct SurfaceDensity {
    const SizeDistribution& size;
    double operator()(double d) const { return size.surface_density(d); }
};

// The line d_b = ratio · d_a on which the per-particle cap δe = 2 min(κa Ra, κb Rb) has its kink;
// 1 where there is none (δe from R*, or no cap): the split then costs nothing in accuracy.
double kink_ratio(const Material& a, const Material& b, NormalModel model) {
    const double ka = a.max_plastic_indentation_ratio, kb = b.max_plastic_indentation_ratio;
    if (model != NormalModel::thornton_ning_capped || a.delta_e_rule != DeltaERule::per_particle) return 1.0;
    if (!(ka > 0.0 && kb > 0.0 && std::isfinite(ka / kb))) return 1.0;
    return ka / kb;
}

// ∫∫ over {d_b ≤ ratio · d_a} (below) of S_a(d_a) S_b(d_b), as Gauss nodes: outer in d_a over the
// pieces of [a_lo, a_hi] where the inner range [b_lo, min(b_hi, ratio d_a)] is not empty and changes
// form at most at its ends, inner in d_b. Calls emit(d_a, d_b, weight).
// The outer rule is Gauss–Radau with the largest size d_a = a_hi as a node: the in-die recovery (the
// unloading end at 1e-4 of the peak) is set by the last contacts to open, those of the largest granules
// with the smallest (δm − δp grows with the size ratio), at the corner (a_hi, b_lo) of the size domain
// that Gauss nodes stay away from. Measured (capped law, to D = 0.9 and back, against 12 nodes): at 3
// nodes the recovery error falls from 4.7 % to 2.1 % and the loading error from 1.2 % to 0.87 %. A Radau
// inner rule at b_lo as well overshoots the recovery (+5.9 % on the MCC card, against −2.4 % without).
// With 1 or 2 nodes a fixed node leaves too few free ones: the loading error grew from 71 % and 8.3 % to
// 175 % and 22 %, so those keep plain Gauss.
template <class Emit>
void region_below(const SurfaceDensity& sa, double a_lo, double a_hi, const SurfaceDensity& sb, double b_lo,
                  double b_hi, double ratio, int nodes, Emit&& emit) {
    const double start = std::max(a_lo, b_lo / ratio), bend = std::clamp(b_hi / ratio, a_lo, a_hi);
    for (const auto& [lo, hi] : {std::pair{start, std::max(start, bend)}, std::pair{std::max(start, bend), a_hi}}) {
        if (!(hi > lo)) continue;
        const bool radau = hi == a_hi && nodes >= 3;
        const QuadratureRule outer = radau ? weighted_gauss_radau(sa, lo, hi, nodes) : weighted_gauss(sa, lo, hi, nodes);
        for (std::size_t i = 0; i < outer.nodes.size(); ++i) {
            const double top = std::min(b_hi, ratio * outer.nodes[i]);
            if (!(top > b_lo)) continue;
            const QuadratureRule inner = weighted_gauss(sb, b_lo, top, nodes);
            for (std::size_t j = 0; j < inner.nodes.size(); ++j)
                emit(outer.nodes[i], inner.nodes[j], outer.weights[i] * inner.weights[j]);
        }
    }
}

}  // namespace

std::vector<PairType> make_pair_types(const Formulation& formulation, NormalModel model, const ClassSet& set) {
    std::vector<PairType> out;
    const int n = static_cast<int>(set.classes.size());
    for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
            const double share = (i == j ? 1.0 : 2.0) * set.surface_share[static_cast<std::size_t>(i)] *
                                 set.surface_share[static_cast<std::size_t>(j)];
            out.push_back(pair_type(formulation, model, set.component[static_cast<std::size_t>(i)],
                                    set.classes[static_cast<std::size_t>(i)].diameter,
                                    set.component[static_cast<std::size_t>(j)],
                                    set.classes[static_cast<std::size_t>(j)].diameter, share));
        }
    }
    return out;
}

std::vector<PairType> make_pair_types(const Formulation& formulation, NormalModel model, int size_nodes) {
    if (formulation.components.empty()) throw InputError("a formulation needs at least one component");
    const std::vector<double> volume = formulation.volume_fractions();
    const std::size_t count = formulation.components.size();
    // Each component's share of the particle surface: volume fraction × surface per volume, 6/d32.
    std::vector<double> surface(count);
    double surface_total = 0.0;
    for (std::size_t k = 0; k < count; ++k) surface_total += surface[k] = volume[k] / formulation.components[k].material.size.sauter_diameter();
    for (auto& x : surface) x /= surface_total;
    std::vector<PairType> out;
    for (std::size_t k = 0; k < count; ++k) {
        for (std::size_t l = k; l < count; ++l) {
            const double factor = (k == l ? 1.0 : 2.0) * surface[k] * surface[l];
            if (!(factor > 0.0)) continue;
            const Material& a = formulation.components[k].material;
            const Material& b = formulation.components[l].material;
            const int ka = static_cast<int>(k), kb = static_cast<int>(l);
            if (!a.size.continuous() || !b.size.continuous()) {
                // Classes on both sides (a discrete or monodisperse component): the tensor surface rule.
                const std::vector<SizeClass> ca = a.size.to_classes(size_nodes), cb = b.size.to_classes(size_nodes);
                const ClassSet sa = make_class_set(ca), sb = make_class_set(cb);
                for (std::size_t i = 0; i < ca.size(); ++i)
                    for (std::size_t j = k == l ? i : 0; j < cb.size(); ++j) {
                        const double pair = (k == l && i != j ? 2.0 : 1.0) * sa.surface_share[i] * sb.surface_share[j];
                        out.push_back(pair_type(formulation, model, ka, ca[i].diameter, kb, cb[j].diameter, factor * pair));
                    }
                continue;
            }
            // Two densities: the square of both ends' sizes split along the cap's kink line, each part by
            // iterated Gauss rules, so that no rule straddles the kink (a tensor rule across it converges
            // only at second order). Within one component the part above the line mirrors the part below.
            const SurfaceDensity sa{a.size}, sb{b.size};
            const double a_lo = a.size.min_diameter, a_hi = a.size.max_diameter;
            const double b_lo = b.size.min_diameter, b_hi = b.size.max_diameter;
            const double norm = integrate_smooth(sa, a_lo, a_hi) * integrate_smooth(sb, b_lo, b_hi);
            const double ratio = kink_ratio(a, b, model);
            auto emit = [&](int first, double d_first, int second, double d_second, double weight) {
                out.push_back(pair_type(formulation, model, first, d_first, second, d_second, factor * weight / norm));
            };
            region_below(sa, a_lo, a_hi, sb, b_lo, b_hi, ratio, size_nodes, [&](double da, double db, double w) {
                emit(ka, da, kb, db, k == l ? 2.0 * w : w);
            });
            if (k == l) continue;
            region_below(sb, b_lo, b_hi, sa, a_lo, a_hi, 1.0 / ratio, size_nodes,
                         [&](double db, double da, double w) { emit(ka, da, kb, db, w); });
        }
    }
    // The Gauss rules integrate each part's measure to rounding only where it is smooth: the shares
    // are normalised so that they sum to 1, as the contacts they stand for.
    double total = 0.0;
    for (const PairType& p : out) total += p.share;
    for (PairType& p : out) p.share /= total;
    return out;
}

double mean_particle_volume(const Formulation& formulation) {
    const std::vector<double> volume = formulation.volume_fractions();
    double particles_per_volume = 0.0;
    for (std::size_t k = 0; k < formulation.components.size(); ++k)
        particles_per_volume += volume[k] / formulation.components[k].material.size.mean_particle_volume();
    return 1.0 / particles_per_volume;
}

}  // namespace granpress::medium
