#pragma once
// E and Py of one granule from its compression between two flat platens (the seed paper's
// single-granule test), with the same contact law as both solvers use for each platen contact.
#include <vector>

#include "granpress/analysis/least_squares.hpp"
#include "granpress/material/material.hpp"

namespace granpress::analysis {

struct PlatenTest {
    std::vector<double> displacement;  // platen approach, m (both contacts together), in test order
    std::vector<double> force;         // N
};

// The force the law predicts along the test's displacement history (loading and unloading).
std::vector<double> platen_force(const Material& m, double radius, NormalModel model, const std::vector<double>& displacement);

// Checks the data first (InputError: too few points, negative or non-finite values, a
// displacement beyond the granule diameter — units off by 10^6 — or a non-monotone loading
// branch). Fits young_modulus and yield_pressure, starting from the card's values.
LeastSquaresResult fit_single_granule(const Material& start, double radius, NormalModel model, const PlatenTest& test);

}  // namespace granpress::analysis
