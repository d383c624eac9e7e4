// Least-squares fits of the short/finite force ratio against L/D for F_mod, eq. (24): the
// paper's form y = 1 + b x + c x^2 (intercept fixed at 1) and a free-intercept quadratic.
#pragma once

#include <vector>

namespace hxtube {

struct QuadraticFit {
    double a = 1, b = 0, c = 0;             // y = a + b x + c x^2
    double se_a = 0, se_b = 0, se_c = 0;    // standard errors (0 for a fixed intercept)
    double r2 = 0;                          // of y about its mean
    double max_abs_residual = 0;
    int n = 0;
    bool fixed_intercept = false;
};

// Needs at least 3 points (2 with the intercept fixed) and 2 distinct x; throws
// std::invalid_argument otherwise.
QuadraticFit fit_quadratic(const std::vector<double>& x, const std::vector<double>& y, bool fix_intercept_at_one);

}  // namespace hxtube
