// The time loop: owns nothing but the loop, calls the stepper and hands every accepted state to
// the observer (Boost.Odeint's integrate_n_steps). A Trajectory carries everything needed to
// continue later, possibly under another system (a stepped-sine sweep's next frequency).
#pragma once

#include <cmath>
#include <cstdint>

#include "hxtube/rk4.hpp"

namespace hxtube {

template <class State, class Evaluation>
struct Sample {
    double t;
    double dt;  // step that led here (0 for the initial state)
    const State& x;
    const Evaluation& ev;
};

template <class System>
struct Trajectory {
    double t = 0;
    typename System::State x;
    typename System::Evaluation ev;
    typename System::Memory mem;
};

struct IntegrateResult {
    StepStatus status = StepStatus::ok;
    double t_end = 0;
    std::int64_t steps = 0;
};

// Re-evaluates the trajectory's state under `sys` at time t with the memory it has (h = 0: the
// wall rate held), e.g. at the start or after the excitation changed.
template <class System>
void restart(const System& sys, Trajectory<System>& tr, double t) {
    tr.t = t;
    tr.ev = sys.evaluate(t, tr.x, tr.mem, 0.0);
    tr.mem = sys.commit(tr.ev);
}

// The initial state with its static wall balance (no wall rate); evaluated twice so that the
// lagged scheme starts from a consistent acceleration.
template <class System>
Trajectory<System> start_trajectory(const System& sys, const typename System::State& x0, double t0) {
    Trajectory<System> tr;
    tr.x = x0;
    tr.mem = {};
    restart(sys, tr, t0);
    restart(sys, tr, t0);
    return tr;
}

// n steps of dt from the trajectory; the observer sees each accepted state (not the start).
template <class System, class Stepper, class Observer>
IntegrateResult advance(const System& sys, const Stepper& stepper, Trajectory<System>& tr,
                        std::int64_t n, double dt, Observer&& observe) {
    IntegrateResult res;
    const double t0 = tr.t;
    for (std::int64_t i = 0; i < n; ++i) {
        double t = tr.t;
        res.status = stepper.do_step(sys, t, tr.x, tr.ev, tr.mem, dt);
        if (res.status != StepStatus::ok) break;
        // Time from the step count, so long runs carry no accumulated rounding.
        tr.t = t0 + static_cast<double>(i + 1) * dt;
        observe(Sample<typename System::State, typename System::Evaluation>{tr.t, dt, tr.x, tr.ev});
        ++res.steps;
    }
    res.t_end = tr.t;
    return res;
}

template <class System, class Stepper, class Observer>
IntegrateResult integrate_const(const System& sys, const Stepper& stepper,
                                const typename System::State& x0, double t0, double t1, double dt,
                                Observer&& observe) {
    Trajectory<System> tr = start_trajectory(sys, x0, t0);
    observe(Sample<typename System::State, typename System::Evaluation>{t0, 0.0, tr.x, tr.ev});
    const auto n = static_cast<std::int64_t>(std::llround((t1 - t0) / dt));
    return advance(sys, stepper, tr, n, dt, observe);
}

}  // namespace hxtube
