// Classical fixed-step fourth-order Runge-Kutta, as in the paper (section 4.2).
//
// The support memory (wall deflection, contact onset, lagged acceleration) is frozen over a step
// and every stage sees the time since it was accepted, so the backward-difference wall rates of
// section 4.1 are taken over the stage offset. The evaluation at the new state is the first stage
// of the next step (first-same-as-last), so a step costs four force evaluations.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "hxtube/time/step_trial.hpp"

namespace hxtube {

template <class System>
class Rk4 {
public:
    using State = typename System::State;
    using Memory = typename System::Memory;
    using Evaluation = typename System::Evaluation;

    static constexpr int order = 4;
    static constexpr bool has_error_estimate = false;

    StepTrial<System> attempt(const System& sys, double t, const State& x, const Evaluation& ev, const Memory& mem,
                              double dt) const {
        StepTrial<System> out;
        const double h2 = 0.5 * dt;
        const Evaluation e2 = sys.evaluate(t + h2, x + h2 * ev.dxdt, mem, h2);
        const Evaluation e3 = sys.evaluate(t + h2, x + h2 * e2.dxdt, mem, h2);
        const Evaluation e4 = sys.evaluate(t + dt, x + dt * e3.dxdt, mem, dt);
        out.x = x + (dt / 6.0) * (ev.dxdt + 2.0 * (e2.dxdt + e3.dxdt) + e4.dxdt);
        out.ev = sys.evaluate(t + dt, out.x, mem, dt);
        out.err = State::Zero(x.size());
        out.evaluations = 4;
        out.h_rate = stage_rate(ev.dxdt, e2.dxdt, e3.dxdt, h2, sys.typical_scale());
        out.status = first_failure(e2, e3, e4, out.ev);
        if (out.ok() && !out.x.allFinite()) out.status = StepStatus::non_finite_state;
        return out;
    }

    // h times |f(x3) - f(x2)| / |x3 - x2|, the second and third stages both at t + h/2 with
    // x3 - x2 = h/2 (k2 - k1): the local rate of the forces along the step (the stiffness
    // detection of Hairer & Wanner, IV.2), in the system's scales.
    static double stage_rate(const State& k1, const State& k2, const State& k3, double h2, const State& scale) {
        double df = 0, dx = 0;
        for (Eigen::Index i = 0; i < scale.size(); ++i)
            if (scale[i] > 0) {
                df += std::pow((k3[i] - k2[i]) / scale[i], 2);
                dx += std::pow(h2 * (k2[i] - k1[i]) / scale[i], 2);
            }
        return dx > 0 ? 2 * h2 * std::sqrt(df / dx) : 0.0;
    }
};

}  // namespace hxtube
