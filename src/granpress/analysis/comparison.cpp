#include "granpress/analysis/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "granpress/analysis/compaction_summary.hpp"
#include "granpress/medium/kinematics.hpp"

namespace granpress::analysis {

std::optional<double> value_at(const Branch& b, const std::vector<double>& y, double at) {
    return interpolate_monotone(b.density, y, at);
}

std::vector<DensityRange> comparison_ranges(double initial_density, double end_density) {
    const double start = initial_density + 0.02;
    return {{fmt::format("{:.2f}-0.70", start), start, 0.70}, {"0.70-0.85", 0.70, 0.85}, {"0.85-end", 0.85, end_density}};
}

std::vector<RangeError> relative_errors(const std::vector<double>& grid, const std::vector<std::optional<double>>& reference,
                                        const std::vector<std::optional<double>>& model,
                                        const std::vector<DensityRange>& ranges, double floor) {
    std::vector<RangeError> out;
    for (const DensityRange& r : ranges) {
        RangeError e{r, 0.0, 0.0, 0};
        double sum2 = 0.0;
        for (std::size_t i = 0; i < grid.size(); ++i) {
            if (grid[i] < r.from || grid[i] > r.to || !reference[i] || !model[i] || *reference[i] <= floor) continue;
            const double rel = (*model[i] - *reference[i]) / *reference[i];
            sum2 += rel * rel;
            e.max = std::max(e.max, std::abs(rel));
            ++e.points;
        }
        e.rms = e.points ? std::sqrt(sum2 / static_cast<double>(e.points)) : 0.0;
        out.push_back(e);
    }
    return out;
}

std::vector<NonAffinityBin> non_affinity(const std::vector<ContactSample>& contacts, double stretch, int bins) {
    std::vector<NonAffinityBin> out(static_cast<std::size_t>(bins));
    for (int k = 0; k < bins; ++k) {
        out[static_cast<std::size_t>(k)].cos_from = static_cast<double>(k) / bins;
        out[static_cast<std::size_t>(k)].cos_to = static_cast<double>(k + 1) / bins;
    }
    for (const ContactSample& c : contacts) {
        const int k = std::min(bins - 1, static_cast<int>(c.initial_cos * bins));
        NonAffinityBin& b = out[static_cast<std::size_t>(std::max(0, k))];
        ++b.contacts;
        b.mean_overlap += c.overlap;
        // Affine image of the initial line of centres (DESIGN 1.6).
        b.mean_affine_overlap += medium::affine_overlap(c.contact_distance, c.initial_distance, stretch, c.initial_cos);
    }
    for (auto& b : out)
        if (b.contacts) {
            b.mean_overlap /= static_cast<double>(b.contacts);
            b.mean_affine_overlap /= static_cast<double>(b.contacts);
        }
    return out;
}

double slope_through(double x0, double y0, const std::vector<double>& x, const std::vector<double>& y, double x_from,
                     double x_to) {
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < x_from || x[i] > x_to) continue;
        sxy += (x[i] - x0) * (y[i] - y0);
        sxx += (x[i] - x0) * (x[i] - x0);
    }
    return sxx > 0.0 ? sxy / sxx : 0.0;
}

}  // namespace granpress::analysis
