#pragma once
// Nonlinear least squares for parameter identification (GSL's trust-region solver), with
// positive parameters fitted in log space and 95 % confidence intervals from the covariance.
#include <functional>
#include <string>
#include <vector>

namespace granpress::analysis {

struct FittedParameter {
    std::string name;
    double value = 0.0;
    double lower = 0.0, upper = 0.0;  // 95 % confidence interval
    double relative_standard_error = 0.0;
};

struct LeastSquaresResult {
    std::vector<FittedParameter> parameters;
    std::vector<double> residuals;  // at the solution
    double rms_residual = 0.0;
    int iterations = 0;
    bool converged = false;
    std::string message;  // GSL's reason when not converged
};

// residual(params, out): fills out (size = number of data points) for the given positive
// parameters. Throws InputError if there are fewer points than parameters + 2.
using ResidualFunction = std::function<void(const std::vector<double>&, std::vector<double>&)>;

LeastSquaresResult fit_positive_parameters(const std::vector<std::string>& names, const std::vector<double>& start,
                                           std::size_t points, const ResidualFunction& residual);

}  // namespace granpress::analysis
