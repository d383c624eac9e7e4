#include "hxtube/analyses/fmod_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace hxtube {

QuadraticFit fit_quadratic(const std::vector<double>& x, const std::vector<double>& y, bool fixed) {
    const int n = static_cast<int>(x.size());
    const int p = fixed ? 2 : 3;
    if (n != static_cast<int>(y.size()) || n < p)
        throw std::invalid_argument("a quadratic fit needs at least " + std::to_string(p) + " points");
    if (std::set<double>(x.begin(), x.end()).size() < static_cast<std::size_t>(fixed ? 2 : 3))
        throw std::invalid_argument("a quadratic fit needs distinct L/D values");
    Eigen::MatrixXd A(n, p);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) {
        if (fixed) { A(i, 0) = x[i]; A(i, 1) = x[i] * x[i]; rhs[i] = y[i] - 1.0; }
        else { A(i, 0) = 1.0; A(i, 1) = x[i]; A(i, 2) = x[i] * x[i]; rhs[i] = y[i]; }
    }
    // QR for the coefficients (well conditioned for L/D in [0, 2]); (A^T A)^-1 for their
    // covariance with the residual variance on n - p degrees of freedom.
    const Eigen::VectorXd beta = A.colPivHouseholderQr().solve(rhs);
    const Eigen::VectorXd res = rhs - A * beta;
    const double dof = std::max(1, n - p);
    const Eigen::MatrixXd cov = (A.transpose() * A).inverse() * (res.squaredNorm() / dof);
    QuadraticFit f;
    f.n = n;
    f.fixed_intercept = fixed;
    if (fixed) {
        f.b = beta[0]; f.c = beta[1];
        f.se_b = std::sqrt(cov(0, 0)); f.se_c = std::sqrt(cov(1, 1));
    } else {
        f.a = beta[0]; f.b = beta[1]; f.c = beta[2];
        f.se_a = std::sqrt(cov(0, 0)); f.se_b = std::sqrt(cov(1, 1)); f.se_c = std::sqrt(cov(2, 2));
    }
    double mean = 0;
    for (double v : y) mean += v;
    mean /= n;
    double ss_tot = 0;
    for (double v : y) ss_tot += (v - mean) * (v - mean);
    f.r2 = ss_tot > 0 ? 1.0 - res.squaredNorm() / ss_tot : 1.0;
    f.max_abs_residual = res.cwiseAbs().maxCoeff();
    return f;
}

}  // namespace hxtube
