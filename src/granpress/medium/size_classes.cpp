#include "granpress/medium/size_classes.hpp"

#include <cmath>
#include <numbers>

#include "granpress/contact/pair.hpp"
#include "granpress/core/error.hpp"

namespace granpress::medium {

ClassSet make_class_set(const std::vector<SizeClass>& classes) {
    if (classes.empty()) throw InputError("size distribution gives no classes");
    ClassSet set;
    set.classes = classes;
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

std::vector<PairType> make_pair_types(const Material& material, NormalModel model, const ClassSet& set) {
    std::vector<PairType> out;
    const int n = static_cast<int>(set.classes.size());
    for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
            PairType p;
            p.class_a = i;
            p.class_b = j;
            p.radius_a = 0.5 * set.classes[i].diameter;
            p.radius_b = 0.5 * set.classes[j].diameter;
            p.contact_distance = p.radius_a + p.radius_b;
            p.share = (i == j ? 1.0 : 2.0) * set.surface_share[i] * set.surface_share[j];
            const auto pair = contact::particle_pair(material, p.radius_a, material, p.radius_b);
            p.law = contact::make_contact_law(pair, model, material.rolling);
            // On every Hertz-type branch (elastic, unloading, capped) kn = 2E*a and kt = (16/3)G*a.
            p.elastic_stiffness_ratio = 2.0 * pair.effective_modulus / p.law.tangential.stiffness_per_radius;
            // Fn/kt = (2/3)(kn/kt)(δ − δp) on those branches (seed eqs. 4 and 6).
            p.limit_per_stiffness = (2.0 / 3.0) * p.elastic_stiffness_ratio;
            out.push_back(p);
        }
    }
    return out;
}

}  // namespace granpress::medium
