// The adaptive scheme's policies, apart from its time loop: the options, the scaled error norm
// of a trial step, and Gustafsson's PI step-size controller.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "hxtube/time/step_trial.hpp"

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

// The trial's error relative to rtol x each component's magnitude (`scale`, the state before and
// after): RMS over the components that can move (one without a scale, a held DOF, stays at
// zero), summed in order so that a tube with held DOF steps exactly as one without them. The
// wall deflections are part of the solution too: their own local error (the System's, relative
// to the clearance) must meet the tolerance as well. Accept when <= 1; infinite for a failed or
// non-finite trial.
template <class System>
double scaled_error(const System& sys, const StepTrial<System>& s, const typename System::State& x,
                    const typename System::State& scale, double rtol) {
    if (!s.ok()) return INFINITY;
    const typename System::State sc = rtol * scale.cwiseMax(x.cwiseAbs()).cwiseMax(s.x.cwiseAbs());
    double sum = 0;
    int active = 0;
    for (Eigen::Index i = 0; i < sc.size(); ++i)
        if (sc[i] > 0) {
            const double r = s.err[i] / sc[i];
            sum += r * r;
            ++active;
        }
    const double err = std::max(active ? std::sqrt(sum / active) : 0.0, sys.wall_error(s.ev) / rtol);
    return std::isfinite(err) ? err : INFINITY;
}

// Gustafsson's PI controller as in Hairer's DOPRI5: the next step from this error and the last
// accepted one, between 0.2x and 10x (5x right after a rejection). Its exponent follows the
// order of the embedded error estimate (4 for Dormand-Prince, as Hairer's).
struct PiController {
    static constexpr double beta = 0.04;
    explicit PiController(int error_order = 4) : alpha(1.0 / (error_order + 1) - 0.75 * beta) {}
    double alpha;
    double err_old = 1e-4;
    bool rejected_last = false;

    double next(double h, double err) const {
        constexpr double safety = 0.9;
        const double fac = err > 0 ? safety * std::pow(err, -alpha) * std::pow(err_old, beta) : 10.0;
        return h * std::clamp(fac, 0.2, rejected_last ? 5.0 : 10.0);
    }
    void accepted(double err) {
        err_old = std::max(err, 1e-4);
        rejected_last = false;
    }
    void rejected() { rejected_last = true; }
};

}  // namespace hxtube
