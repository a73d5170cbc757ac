#include "granpress/core/weighted_gauss.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress {
namespace {

// Gauss–Legendre on [−1, 1] by Golub–Welsch (α = 0, β_k = k²/(4k² − 1)).
QuadratureRule legendre(int count) {
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(count, count);
    for (int k = 1; k < count; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi);
    QuadratureRule rule;
    for (int i = 0; i < count; ++i) {
        rule.nodes.push_back(eigen.eigenvalues()(i));
        rule.weights.push_back(2.0 * eigen.eigenvectors()(0, i) * eigen.eigenvectors()(0, i));
    }
    return rule;
}

// The fine grid both functions below use: 32 panels of 16-point Gauss–Legendre on [−1, 1].
struct FineGrid {
    std::vector<double> nodes, weights;
    FineGrid() {
        const QuadratureRule panel = legendre(16);
        constexpr int panels = 32;
        for (int p = 0; p < panels; ++p)
            for (std::size_t i = 0; i < panel.nodes.size(); ++i) {
                nodes.push_back(-1.0 + (2.0 * p + 1.0 + panel.nodes[i]) / panels);
                weights.push_back(panel.weights[i] / panels);
            }
    }
};

const FineGrid& fine_grid() {
    static const FineGrid grid;
    return grid;
}

}  // namespace

double integrate_smooth(const std::function<double(double)>& f, double a, double b) {
    const FineGrid& grid = fine_grid();
    double sum = 0.0;
    for (std::size_t m = 0; m < grid.nodes.size(); ++m) sum += grid.weights[m] * f(0.5 * (a + b) + 0.5 * (b - a) * grid.nodes[m]);
    return 0.5 * (b - a) * sum;
}

namespace {

// The rule of `count` nodes for `weight` on [a, b]; with `upper_node`, Gauss–Radau: the last node fixed
// at b (Golub 1973: the last diagonal entry of the Jacobi matrix set so that b is an eigenvalue).
QuadratureRule weighted_rule(const std::function<double(double)>& weight, double a, double b, int count,
                             bool upper_node) {
    if (count < 1 || count > 64) throw InputError(fmt::format("a weighted Gauss rule of {} nodes: use 1 to 64", count));
    if (!(b > a)) throw InputError(fmt::format("a weighted Gauss rule on [{:g}, {:g}]: the interval is empty", a, b));
    // The discrete measure, in t ∈ [−1, 1] for conditioning.
    const FineGrid& grid = fine_grid();
    const std::vector<double>& t = grid.nodes;
    std::vector<double> w;
    for (std::size_t m = 0; m < t.size(); ++m) {
        const double wx = weight(0.5 * (a + b) + 0.5 * (b - a) * t[m]);
        if (!(wx >= 0.0) || !std::isfinite(wx))
            throw InputError("a weighted Gauss rule needs a finite, non-negative weight function");
        w.push_back(wx * grid.weights[m]);
    }
    // Stieltjes: p_{k+1} = (t − α_k) p_k − β_k p_{k−1}, the inner products on the discrete measure.
    const auto n = static_cast<std::size_t>(count);
    std::vector<double> alpha(n), beta(n);
    std::vector<double> p(t.size(), 1.0), previous(t.size(), 0.0);
    double norm_previous = 1.0;
    for (std::size_t k = 0; k < n; ++k) {
        double norm = 0.0, first = 0.0;
        for (std::size_t m = 0; m < t.size(); ++m) {
            norm += w[m] * p[m] * p[m];
            first += w[m] * t[m] * p[m] * p[m];
        }
        if (!(norm > 0.0)) throw InputError("a weighted Gauss rule needs a weight with positive integral");
        alpha[k] = first / norm;
        beta[k] = k == 0 ? norm : norm / norm_previous;
        for (std::size_t m = 0; m < t.size(); ++m) {
            const double next = (t[m] - alpha[k]) * p[m] - (k == 0 ? 0.0 : beta[k]) * previous[m];
            previous[m] = p[m];
            p[m] = next;
        }
        norm_previous = norm;
    }
    if (upper_node && n > 1) {
        // α_{n−1} = τ − β_{n−1} π_{n−2}(τ)/π_{n−1}(τ) at τ = 1 (x = b), π the monic polynomials above.
        double pi_previous = 0.0, pi = 1.0;  // π_{−1}(τ), π_0(τ)
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const double next = (1.0 - alpha[k]) * pi - (k == 0 ? 0.0 : beta[k]) * pi_previous;
            pi_previous = pi;
            pi = next;
        }
        alpha[n - 1] = 1.0 - beta[n - 1] * pi_previous / pi;
    } else if (upper_node) {
        alpha[0] = 1.0;  // one node: at b, with the whole weight
    }
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(count, count);
    for (std::size_t k = 0; k < n; ++k) jacobi(k, k) = alpha[k];
    for (std::size_t k = 1; k < n; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(beta[k]);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi);
    QuadratureRule rule;
    for (int i = 0; i < count; ++i) {
        const double v = eigen.eigenvectors()(0, i);
        rule.nodes.push_back(0.5 * (a + b) + 0.5 * (b - a) * eigen.eigenvalues()(i));
        rule.weights.push_back(0.5 * (b - a) * beta[0] * v * v);
    }
    if (upper_node) rule.nodes.back() = b;  // the eigenvalue is 1 to rounding
    return rule;
}

}  // namespace

QuadratureRule weighted_gauss(const std::function<double(double)>& weight, double a, double b, int count) {
    return weighted_rule(weight, a, b, count, false);
}

QuadratureRule weighted_gauss_radau(const std::function<double(double)>& weight, double a, double b, int count) {
    return weighted_rule(weight, a, b, count, true);
}

}  // namespace granpress
