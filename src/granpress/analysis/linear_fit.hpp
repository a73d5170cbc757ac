#pragma once
// Ordinary least squares of a straight line: the building block of the Heckel and Kawakita fits.
#include <cstddef>
#include <vector>

namespace granpress::analysis {

struct LinearFit {
    double slope = 0.0, intercept = 0.0;
    double r_squared = 0.0;
    std::size_t points = 0;
};

// InputError-free: fewer than two distinct x give points = 0 (the caller reports it).
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace granpress::analysis
