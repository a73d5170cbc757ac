#include "granpress/analysis/least_squares.hpp"

#include <cmath>
#include <exception>
#include <fmt/format.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "granpress/core/error.hpp"

namespace granpress::analysis {
namespace {

struct Problem {
    const ResidualFunction* residual;
    std::vector<double> parameters, values;
    std::exception_ptr error;  // C++ exceptions never cross GSL's C frames
};

int evaluate(const gsl_vector* x, void* data, gsl_vector* f) {
    auto& p = *static_cast<Problem*>(data);
    try {
        for (std::size_t i = 0; i < p.parameters.size(); ++i) p.parameters[i] = std::exp(gsl_vector_get(x, i));
        (*p.residual)(p.parameters, p.values);
        for (std::size_t i = 0; i < p.values.size(); ++i) {
            if (!std::isfinite(p.values[i])) return GSL_EDOM;
            gsl_vector_set(f, i, p.values[i]);
        }
        return GSL_SUCCESS;
    } catch (...) {
        p.error = std::current_exception();
        return GSL_EBADFUNC;
    }
}

struct Workspace {
    gsl_multifit_nlinear_workspace* w;
    ~Workspace() { gsl_multifit_nlinear_free(w); }
};
struct Matrix {
    gsl_matrix* m;
    ~Matrix() { gsl_matrix_free(m); }
};
struct Vector {
    gsl_vector* v;
    ~Vector() { gsl_vector_free(v); }
};

}  // namespace

LeastSquaresResult fit_positive_parameters(const std::vector<std::string>& names, const std::vector<double>& start,
                                           std::size_t points, const ResidualFunction& residual) {
    const std::size_t p = names.size();
    if (points < p + 2)
        throw InputError(fmt::format("too few data points to fit {} parameters: {} given, at least {} needed", p,
                                     points, p + 2));
    gsl_set_error_handler_off();
    Problem problem{&residual, std::vector<double>(p), std::vector<double>(points), nullptr};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = evaluate;
    fdf.df = nullptr;  // forward-difference Jacobian
    fdf.fvv = nullptr;
    fdf.n = points;
    fdf.p = p;
    fdf.params = &problem;
    gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
    Workspace work{gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, points, p)};
    Vector x{gsl_vector_alloc(p)};
    for (std::size_t i = 0; i < p; ++i) {
        if (!(start[i] > 0.0)) throw InputError(fmt::format("start value of {} must be positive", names[i]));
        gsl_vector_set(x.v, i, std::log(start[i]));
    }
    LeastSquaresResult result;
    int status = gsl_multifit_nlinear_init(x.v, &fdf, work.w);
    int info = 0;
    if (status == GSL_SUCCESS)
        status = gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-12, nullptr, nullptr, &info, work.w);
    if (problem.error) std::rethrow_exception(problem.error);
    result.converged = status == GSL_SUCCESS;
    result.message = status == GSL_SUCCESS ? "converged" : gsl_strerror(status);
    result.iterations = static_cast<int>(gsl_multifit_nlinear_niter(work.w));

    const gsl_vector* solution = gsl_multifit_nlinear_position(work.w);
    const gsl_vector* f = gsl_multifit_nlinear_residual(work.w);
    double chi2 = 0.0;
    gsl_blas_ddot(f, f, &chi2);
    result.residuals.assign(f->data, f->data + points);
    result.rms_residual = std::sqrt(chi2 / static_cast<double>(points));
    Matrix covariance{gsl_matrix_alloc(p, p)};
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work.w), 0.0, covariance.m);
    const double dof = static_cast<double>(points - p);
    const double variance = chi2 / dof;
    const double t = gsl_cdf_tdist_Pinv(0.975, dof);
    for (std::size_t i = 0; i < p; ++i) {
        const double log_value = gsl_vector_get(solution, i);
        const double se = std::sqrt(std::max(0.0, variance * gsl_matrix_get(covariance.m, i, i)));
        result.parameters.push_back({names[i], std::exp(log_value), std::exp(log_value - t * se),
                                     std::exp(log_value + t * se), se});
    }
    return result;
}

}  // namespace granpress::analysis
