// The time loop: owns nothing but the loop, calls the stepper and hands every accepted state to
// the observer (Boost.Odeint's integrate_const).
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

struct IntegrateResult {
    StepStatus status = StepStatus::ok;
    double t_end = 0;
    std::int64_t steps = 0;
};

template <class System, class Stepper, class Observer>
IntegrateResult integrate_const(const System& sys, const Stepper& stepper,
                                typename System::State x, double t0, double t1, double dt,
                                Observer&& observe) {
    using Memory = typename System::Memory;
    // The initial wall balance is static: no wall rate, no lagged acceleration.
    Memory mem{};
    auto ev = sys.evaluate(t0, x, mem, 0.0);
    mem = System::commit(ev);
    ev = sys.evaluate(t0, x, mem, 0.0);  // lagged scheme: start with a consistent a_lag
    mem = System::commit(ev);
    observe(Sample<typename System::State, decltype(ev)>{t0, 0.0, x, ev});
    IntegrateResult res;
    res.t_end = t0;
    // Step count from the span, so the end time carries no accumulated rounding.
    const auto n = static_cast<std::int64_t>(std::llround((t1 - t0) / dt));
    double t = t0;
    for (std::int64_t i = 0; i < n; ++i) {
        res.status = stepper.do_step(sys, t, x, ev, mem, dt);
        if (res.status != StepStatus::ok) break;
        t = t0 + static_cast<double>(i + 1) * dt;
        observe(Sample<typename System::State, decltype(ev)>{t, dt, x, ev});
        ++res.steps;
    }
    res.t_end = t;
    return res;
}

}  // namespace hxtube
