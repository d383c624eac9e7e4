// Safeguarded Newton iteration for the wall deflection Xw, eq. (16)-(17).
//
// The residual R(Xw) = K Xw (1 + 1.5 beta |Xw| Xw'/Xw) + Fsqn(e - Xw, ...) is singular at both
// ends of the physical range (the effective film closes), so plain Newton can leave the range or
// cycle. This solver keeps a bracket [lo, hi] that always holds the root, takes a Newton step
// (finite-difference slope first, secant slopes after) when it stays strictly inside the
// bracket, and bisects otherwise: it cannot diverge and never evaluates R outside (lo, hi).
#pragma once

#include <cmath>

namespace hxtube {

struct WallSolve {
    double Xw = 0;
    int iterations = 0;
    bool converged = false;
};

struct WallSolverOptions {
    double rel_tol = 1e-10;  // on Xw, relative to the distance to the closing end (film thickness)
    int max_iterations = 200;  // bisection alone needs about 60 over the full range
};

// R must be negative toward lo and positive toward hi (true at both singular ends: the film
// resists closing without bound). lo < guess < hi.
template <class Residual>
WallSolve solve_wall_deflection(Residual&& R, double guess, double lo, double hi,
                                const WallSolverOptions& opt = {}) {
    double a = lo, b = hi;
    double x = guess, fx = R(x);
    // First slope by a forward difference scaled to the distance from the nearer singular end.
    double h = 1e-7 * std::fmin(x - lo, hi - x);
    double xp = x + h, fp = R(xp);
    WallSolve out;
    for (out.iterations = 1; out.iterations <= opt.max_iterations; ++out.iterations) {
        if (fx == 0.0) break;
        if (fx < 0) a = x; else b = x;
        const double slope = (fp - fx) / (xp - x);
        double next = x - fx / slope;
        if (!(next > a && next < b) || !std::isfinite(next)) next = 0.5 * (a + b);
        const double tol = opt.rel_tol * (next - lo);
        xp = x; fp = fx;
        x = next; fx = R(x);
        if (std::abs(x - xp) <= tol || b - a <= tol) {
            out.converged = std::isfinite(fx);
            break;
        }
    }
    if (fx == 0.0) out.converged = true;
    out.Xw = x;
    return out;
}

}  // namespace hxtube
