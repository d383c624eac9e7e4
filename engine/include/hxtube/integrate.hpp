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

// Re-evaluates the trajectory's state under `sys` at time t, e.g. at the start or after the
// excitation changed. The wall balance is solved as if the memory had been accepted `h0` earlier
// (one step): the wall may then move with the tube, which keeps the balance well posed however
// fast the tube starts (holding the wall rate at its remembered value is not: at high speed no
// deflection in the physical range balances the film).
template <class System>
void restart(const System& sys, Trajectory<System>& tr, double t, double h0) {
    tr.t = t;
    tr.ev = sys.evaluate(t, tr.x, tr.mem, h0);
    tr.mem = sys.commit(tr.ev);
}

// The initial state, the wall undeformed one step before; evaluated twice so that the lagged
// scheme starts from a consistent acceleration.
template <class System>
Trajectory<System> start_trajectory(const System& sys, const typename System::State& x0, double t0, double h0) {
    Trajectory<System> tr;
    tr.x = x0;
    tr.mem = {};
    restart(sys, tr, t0, h0);
    tr.mem = tr.mem.undeformed();  // keep only the acceleration just found
    restart(sys, tr, t0, h0);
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
    Trajectory<System> tr = start_trajectory(sys, x0, t0, dt);
    observe(Sample<typename System::State, typename System::Evaluation>{t0, 0.0, tr.x, tr.ev});
    const auto n = static_cast<std::int64_t>(std::llround((t1 - t0) / dt));
    return advance(sys, stepper, tr, n, dt, observe);
}

}  // namespace hxtube
