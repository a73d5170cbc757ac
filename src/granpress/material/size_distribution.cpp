#include "granpress/material/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "granpress/core/weighted_gauss.hpp"

namespace granpress {
namespace {

// Moment <d^k> of the number distribution over [a, b] (unnormalised; smooth integrand).
double moment(const SizeDistribution& s, double a, double b, int k) {
    return integrate_smooth([&](double d) { return s.number_density(d) * std::pow(d, k); }, a, b);
}

}  // namespace

// For uniform-by-volume the volume density is constant, so the number density goes as d^-3.
double SizeDistribution::number_density(double d) const {
    switch (shape) {
    case SizeShape::uniform_by_volume: return 1.0 / (d * d * d);
    case SizeShape::log_normal: {
        const double z = std::log(d / median_diameter) / std::log(geometric_std);
        return std::exp(-0.5 * z * z) / d;
    }
    default: return 0.0;
    }
}

double SizeDistribution::smallest() const {
    switch (shape) {
    case SizeShape::monodisperse: return diameter;
    case SizeShape::discrete:
        return std::min_element(classes.begin(), classes.end(),
                                [](auto& a, auto& b) { return a.diameter < b.diameter; })->diameter;
    default: return min_diameter;
    }
}

double SizeDistribution::largest() const {
    switch (shape) {
    case SizeShape::monodisperse: return diameter;
    case SizeShape::discrete:
        return std::max_element(classes.begin(), classes.end(),
                                [](auto& a, auto& b) { return a.diameter < b.diameter; })->diameter;
    default: return max_diameter;
    }
}

std::vector<SizeClass> SizeDistribution::to_classes(int count) const {
    if (shape == SizeShape::monodisperse) return {{diameter, 1.0}};
    if (shape == SizeShape::discrete) return classes;
    // Contacts land on granules by surface, so the medium's pair sums are integrals over the
    // surface measure n(d) d² in both ends' sizes: its Gauss rule is the best `count` classes.
    const QuadratureRule rule = weighted_gauss([&](double d) { return surface_density(d); },
                                               min_diameter, max_diameter, std::clamp(count, 1, 64));
    std::vector<SizeClass> out;
    double total_volume = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        out.push_back({rule.nodes[i], rule.weights[i] * rule.nodes[i]});  // volume = surface × d (× 1/6)
        total_volume += out.back().volume_fraction;
    }
    for (auto& c : out) c.volume_fraction /= total_volume;
    return out;
}

double SizeDistribution::mean_particle_volume() const {
    const double pi_6 = std::numbers::pi / 6.0;
    switch (shape) {
    case SizeShape::monodisperse: return pi_6 * diameter * diameter * diameter;
    case SizeShape::discrete: {
        double number = 0.0;  // per unit solid volume
        for (auto& c : classes) number += c.volume_fraction / (pi_6 * std::pow(c.diameter, 3));
        return 1.0 / number;
    }
    default:
        return pi_6 * moment(*this, min_diameter, max_diameter, 3) / moment(*this, min_diameter, max_diameter, 0);
    }
}

double SizeDistribution::sample_diameter(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    switch (shape) {
    case SizeShape::monodisperse: return diameter;
    case SizeShape::uniform_by_volume: {
        // Inverse CDF of the number density d^-3 on [a, b].
        const double ia = 1.0 / (min_diameter * min_diameter), ib = 1.0 / (max_diameter * max_diameter);
        return 1.0 / std::sqrt(ia - unit(rng) * (ia - ib));
    }
    case SizeShape::log_normal: {
        std::lognormal_distribution<double> ln(std::log(median_diameter), std::log(geometric_std));
        for (;;) {  // truncation by rejection; the card checks the window holds real mass
            const double d = ln(rng);
            if (d >= min_diameter && d <= max_diameter) return d;
        }
    }
    case SizeShape::discrete: {
        // Classes carry volume fractions; by number each weighs fraction / d^3.
        std::vector<double> weights;
        for (auto& c : classes) weights.push_back(c.volume_fraction / std::pow(c.diameter, 3));
        std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
        return classes[pick(rng)].diameter;
    }
    }
    return diameter;
}

double SizeDistribution::sauter_diameter() const {
    switch (shape) {
    case SizeShape::monodisperse: return diameter;
    case SizeShape::discrete: {
        double n3 = 0.0, n2 = 0.0;
        for (auto& c : classes) {
            const double number = c.volume_fraction / std::pow(c.diameter, 3);
            n3 += number * std::pow(c.diameter, 3);
            n2 += number * c.diameter * c.diameter;
        }
        return n3 / n2;
    }
    default:
        return moment(*this, min_diameter, max_diameter, 3) / moment(*this, min_diameter, max_diameter, 2);
    }
}

}  // namespace granpress
