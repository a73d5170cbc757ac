#include "granpress/material/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace granpress {
namespace {

// Number density in d, unnormalised. For uniform-by-volume the volume density is constant,
// so the number density goes as d^-3.
double number_density(const SizeDistribution& s, double d) {
    switch (s.shape) {
    case SizeShape::uniform_by_volume: return 1.0 / (d * d * d);
    case SizeShape::log_normal: {
        const double z = std::log(d / s.median_diameter) / std::log(s.geometric_std);
        return std::exp(-0.5 * z * z) / d;
    }
    default: return 0.0;
    }
}

// Moment <d^k> of the number distribution over [a, b] by composite Simpson (smooth integrand).
double moment(const SizeDistribution& s, double a, double b, int k) {
    const int n = 64;
    const double h = (b - a) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double d = a + i * h;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * number_density(s, d) * std::pow(d, k);
    }
    return sum * h / 3.0;
}

}  // namespace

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
    count = std::max(count, 1);
    std::vector<SizeClass> out;
    const double width = (max_diameter - min_diameter) / count;
    double total_volume = 0.0;
    for (int i = 0; i < count; ++i) {
        const double a = min_diameter + i * width, b = a + width;
        const double n0 = moment(*this, a, b, 0), n3 = moment(*this, a, b, 3);
        out.push_back({std::cbrt(n3 / n0), n3});
        total_volume += n3;
    }
    for (auto& c : out) c.volume_fraction /= total_volume;
    return out;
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
