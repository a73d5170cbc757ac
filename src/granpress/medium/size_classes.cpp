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

ClassSet make_class_set(const Formulation& formulation, int classes_per_component) {
    if (formulation.components.empty()) throw InputError("a formulation needs at least one component");
    const std::vector<double> volume = formulation.volume_fractions();
    std::vector<SizeClass> classes;
    std::vector<int> component;
    for (std::size_t k = 0; k < formulation.components.size(); ++k)
        for (SizeClass c : formulation.components[k].material.size.to_classes(classes_per_component)) {
            c.volume_fraction *= volume[k];
            classes.push_back(c);
            component.push_back(static_cast<int>(k));
        }
    ClassSet set = make_class_set(classes);
    set.component = std::move(component);
    // N_v = D / v̄ scales every stress: the mean volume by number is taken exactly from the
    // distributions, not from the classes (whose nodes are chosen for the pair sums).
    double particles_per_volume = 0.0;
    for (std::size_t k = 0; k < formulation.components.size(); ++k)
        particles_per_volume += volume[k] / formulation.components[k].material.size.mean_particle_volume();
    set.mean_particle_volume = 1.0 / particles_per_volume;
    return set;
}

std::vector<PairType> make_pair_types(const Formulation& formulation, NormalModel model, const ClassSet& set) {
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
            const Material& a = formulation.components[static_cast<std::size_t>(set.component[static_cast<std::size_t>(i)])].material;
            const Material& b = formulation.components[static_cast<std::size_t>(set.component[static_cast<std::size_t>(j)])].material;
            const auto pair = contact::particle_pair(a, p.radius_a, b, p.radius_b);
            p.law = contact::make_contact_law(pair, model, a.rolling);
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
