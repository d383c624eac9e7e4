// Safeguarded Newton iteration for the wall deflection Xw, eq. (16)-(17).
//
// The residual R(Xw) = K Xw (1 + 1.5 beta |Xw| Xw'/Xw) + Fsqn(e - Xw, ...) is singular at both
// ends of the physical range (the effective film closes), so plain Newton can leave the range or
// cycle. This solver keeps a bracket [a, b] that always holds the root, takes a Newton step
// (the caller's slope or a finite-difference one first, secant slopes after) when it lands
// strictly inside the bracket and is less than half the step before it (as Numerical Recipes'
// rtsafe), and bisects otherwise: it cannot diverge and never evaluates R outside (lo, hi).
#pragma once

#include <cmath>
#include <limits>

#include "hxtube/core/numerics.hpp"

namespace hxtube {

struct WallSolve {
    double Xw = 0;
    int iterations = 0;
    bool converged = false;
    bool no_root = false;  // R < 0 up to the far end: no balance inside the range
    double slope = 0;      // the last secant slope dR/dXw (0: none), a later solve's first
};

struct WallSolverOptions {
    double residual_tol = numerics::kWallResidualTol_N;  // |R| in residual units (N for the wall balance)
    int max_iterations = numerics::kWallMaxIterations;
};

// R must be negative toward lo and positive toward hi (true at both singular ends: the film
// resists closing without bound). lo < guess < hi. `slope` > 0: dR/dXw near the guess (an
// earlier solve's of the same residual), which saves the first slope's evaluation.
template <class Residual>
WallSolve solve_wall_deflection(Residual&& R, double guess, double lo, double hi,
                                const WallSolverOptions& opt = {}, double slope = 0) {
    double a = lo, b = hi;
    double x = guess, fx = R(x);
    // Else the first slope by a forward difference scaled to the distance from the nearer
    // singular end. A given slope stands as a secant through a point one unit of R away.
    double xp, fp;
    if (slope > 0) {
        xp = x + 1.0 / slope;
        fp = fx + 1.0;
    } else {
        xp = x + numerics::kWallSlopeStep * std::fmin(x - lo, hi - x);
        fp = R(xp);
    }
    double step_before = b - a;
    WallSolve out;
    out.slope = (fp - fx) / (xp - x);
    for (out.iterations = 1; out.iterations <= opt.max_iterations; ++out.iterations) {
        if (!std::isfinite(fx)) break;
        if (std::abs(fx) <= opt.residual_tol) { out.converged = true; break; }
        if (fx < 0) a = x; else b = x;
        // Nothing representable is left between the bracket ends.
        if (b - a <= numerics::kWallBracketUlps * std::numeric_limits<double>::epsilon() * std::fmax(std::abs(a), std::abs(b))) {
            out.converged = true;
            break;
        }
        double next = x - fx * (xp - x) / (fp - fx);
        out.slope = (fp - fx) / (xp - x);
        if (!(next > a && next < b) || std::abs(next - x) > 0.5 * step_before) next = 0.5 * (a + b);
        step_before = std::abs(next - x);
        xp = x; fp = fx;
        x = next; fx = R(x);
    }
    out.Xw = x;
    // Converging onto the far end means R stayed negative up to it: the balance has no root in
    // the physical range, which must not pass as one. Converging onto the closing end (lo) is a
    // result: the film cannot keep the wall off, its thickness goes to zero and the asperities
    // take over.
    if (out.converged && !(x < hi - numerics::kWallFarEndFraction * (hi - lo))) {
        out.converged = false;
        out.no_root = true;
    }
    return out;
}

}  // namespace hxtube
