// Adaptive embedded Runge-Kutta (Dormand-Prince 5(4), first-same-as-last) with Gustafsson's PI
// step-size controller, and the zone and stick changes of the supports located as events: a
// step whose end is in another discrete mode than its start is cut back by bisection until the
// switch lies inside a step of at most `event_time_tol_s`, so no stage of a long step straddles
// a change of the force law. The fluid inertia is the exact added mass of every stage; the
// support memory is frozen over a step as for Rk4 (docs/PERFORMANCE.md, "Adaptive scheme").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hxtube/rk4.hpp"

namespace hxtube {

struct AdaptiveOptions {
    double rtol = 1e-7;           // local error per step relative to each component's scale
    double max_step_s = 1e-5;
    double initial_step_s = 1e-6;
    double event_time_tol_s = 1e-9;
    int max_rejections = 60;      // consecutive, then the run fails (every loop is bounded)
    // Accepted steps at most this many times what the largest step would need.
    double max_steps_factor = 1000;
};

struct AdaptiveCounters {
    std::int64_t accepted = 0, rejected = 0, events = 0, evaluations = 0;
};

template <class System>
class Dopri5 {
public:
    using State = typename System::State;
    using Memory = typename System::Memory;
    using Evaluation = typename System::Evaluation;

    struct Trial {
        bool ok = false;
        State x;
        Evaluation ev;
        double err = 0;  // scaled error norm, accept when <= 1
    };

    // One trial step of size h from (t, x) with the evaluation `ev` there; nothing is committed.
    // `scale` is the per-component magnitude the error is relative to.
    Trial attempt(const System& sys, double t, const State& x, const Evaluation& ev, const Memory& mem,
                  double h, const State& scale, double rtol, AdaptiveCounters& n) const {
        // Dormand & Prince (1980), the coefficients of Hairer, Norsett & Wanner, Table II.5.2.
        constexpr double a21 = 1.0 / 5;
        constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
        constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
        constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
        constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                         a65 = -5103.0 / 18656;
        constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
        constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                         e6 = 22.0 / 525, e7 = -1.0 / 40;
        Trial out;
        const State& k1 = ev.dxdt;
        auto stage = [&](double c, const State& xs) {
            ++n.evaluations;
            return sys.evaluate(t + c * h, xs, mem, c * h);
        };
        const Evaluation s2 = stage(1.0 / 5, x + h * a21 * k1);
        const Evaluation s3 = stage(3.0 / 10, x + h * (a31 * k1 + a32 * s2.dxdt));
        const Evaluation s4 = stage(4.0 / 5, x + h * (a41 * k1 + a42 * s2.dxdt + a43 * s3.dxdt));
        const Evaluation s5 = stage(8.0 / 9, x + h * (a51 * k1 + a52 * s2.dxdt + a53 * s3.dxdt + a54 * s4.dxdt));
        const Evaluation s6 =
            stage(1.0, x + h * (a61 * k1 + a62 * s2.dxdt + a63 * s3.dxdt + a64 * s4.dxdt + a65 * s5.dxdt));
        if (!(s2.ok() && s3.ok() && s4.ok() && s5.ok() && s6.ok())) return out;
        out.x = x + h * (b1 * k1 + b3 * s3.dxdt + b4 * s4.dxdt + b5 * s5.dxdt + b6 * s6.dxdt);
        if (!out.x.allFinite()) return out;
        out.ev = stage(1.0, out.x);
        if (!out.ev.ok()) return out;
        const State err = h * (e1 * k1 + e3 * s3.dxdt + e4 * s4.dxdt + e5 * s5.dxdt + e6 * s6.dxdt + e7 * out.ev.dxdt);
        const State sc = rtol * scale.cwiseMax(x.cwiseAbs()).cwiseMax(out.x.cwiseAbs());
        // RMS over the components that can move: one without a scale (a held DOF) stays at zero.
        // Summed in order, so that a tube with held DOF steps exactly as one without them.
        double sum = 0;
        int active = 0;
        for (Eigen::Index i = 0; i < sc.size(); ++i)
            if (sc[i] > 0) {
                const double r = err[i] / sc[i];
                sum += r * r;
                ++active;
            }
        // The wall deflections are part of the solution too: their own local error (the
        // System's, relative to the clearance) must meet the tolerance as well.
        out.err = std::max(active ? std::sqrt(sum / active) : 0.0, sys.wall_error(out.ev) / rtol);
        out.ok = std::isfinite(out.err);
        return out;
    }
};

// Gustafsson's PI controller as in Hairer's DOPRI5: the next step from this error and the last
// accepted one, between 0.2x and 10x (5x right after a rejection).
struct PiController {
    double err_old = 1e-4;
    bool rejected_last = false;

    double next(double h, double err) const {
        constexpr double beta = 0.04, alpha = 0.2 - 0.75 * beta, safety = 0.9;
        const double fac = err > 0 ? safety * std::pow(err, -alpha) * std::pow(err_old, beta) : 10.0;
        return h * std::clamp(fac, 0.2, rejected_last ? 5.0 : 10.0);
    }
};

}  // namespace hxtube
