#pragma once
// The effective medium against DEM (issue 5): curves on a common density grid, relative errors
// per density range, and the non-affinity of contact overlaps by initial orientation.
#include <optional>
#include <string>
#include <vector>

namespace granpress::analysis {

// A loading branch sampled along increasing relative density.
struct Branch {
    std::vector<double> density, axial, radial, coordination, plastic, capped;
};

// y(at) by linear interpolation along increasing x; nullopt outside [x.front(), x.back()].
std::optional<double> value_at(const Branch& b, const std::vector<double>& y, double at);

struct DensityRange {
    std::string label;  // "0.70-0.85", "0.85-end"
    double from = 0.0, to = 0.0;
};

// The ranges of issue 5: [D0+0.02, 0.70], [0.70, 0.85], [0.85, end].
std::vector<DensityRange> comparison_ranges(double initial_density, double end_density);

struct RangeError {
    DensityRange range;
    double rms = 0.0, max = 0.0;  // of (model − reference)/reference
    std::size_t points = 0;       // grid points in the range where both are defined and reference > 0
};

// Over grid points; a reference value ≤ `floor` is skipped (a relative error is meaningless there).
std::vector<RangeError> relative_errors(const std::vector<double>& grid, const std::vector<std::optional<double>>& reference,
                                        const std::vector<std::optional<double>>& model,
                                        const std::vector<DensityRange>& ranges, double floor);

// One DEM contact as the affine model sees it.
struct ContactSample {
    double initial_cos = 0.0;       // |cos θ0|
    double initial_distance = 0.0;  // centre distance in the filled bed, m
    double contact_distance = 0.0;  // R_a + R_b, m
    double overlap = 0.0;           // DEM overlap now, m (may be < 0 for a separated contact with history)
};

struct NonAffinityBin {
    double cos_from = 0.0, cos_to = 0.0;
    std::size_t contacts = 0;
    double mean_overlap = 0.0;         // DEM
    double mean_affine_overlap = 0.0;  // (R_a + R_b) − r s(λ, c) for the same contacts
};

// `stretch` = H/H0 of the bed when the contacts were recorded.
std::vector<NonAffinityBin> non_affinity(const std::vector<ContactSample>& contacts, double stretch, int bins);

// Least-squares slope of y(x) through the fixed point (x0, y0): the contact-formation rate dZ/dD.
double slope_through(double x0, double y0, const std::vector<double>& x, const std::vector<double>& y, double x_from,
                     double x_to);

}  // namespace granpress::analysis
