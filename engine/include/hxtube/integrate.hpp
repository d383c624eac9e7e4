// The time loop: owns nothing but the loop, calls the stepper and hands every accepted state to
// the observer (Boost.Odeint's integrate_n_steps). A Trajectory carries everything needed to
// continue later, possibly under another system (a stepped-sine sweep's next frequency).
#pragma once

#include <cmath>
#include <cstdint>

#include "hxtube/dopri5.hpp"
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

// Adaptive steps from t0 to t1 (Dopri5, PI control, events). A step that fails (wall Newton,
// non-finite state) or misses the tolerance is retried shorter; a step whose end is in another
// discrete mode (System::mode) is cut back by bisection until the switch lies in a step of at
// most event_time_tol_s, which is then taken as it is. The observer sees every accepted step.
template <class System, class Observer>
IntegrateResult integrate_adaptive(const System& sys, const typename System::State& x0, double t0, double t1,
                                   const AdaptiveOptions& o, Observer&& observe, AdaptiveCounters* counters = nullptr) {
    using State = typename System::State;
    using Trial = typename Dopri5<System>::Trial;
    const Dopri5<System> dp;
    PiController pi;
    AdaptiveCounters n;
    Trajectory<System> tr = start_trajectory(sys, x0, t0, o.initial_step_s);
    n.evaluations = 2;
    observe(Sample<State, typename System::Evaluation>{t0, 0.0, tr.x, tr.ev});
    State scale = sys.typical_scale().cwiseMax(x0.cwiseAbs());
    IntegrateResult res;
    auto try_step = [&](double h) { return dp.attempt(sys, tr.t, tr.x, tr.ev, tr.mem, h, scale, o.rtol, n); };
    auto accept = [&](const Trial& s, double h) {
        tr.t = tr.t + h;
        tr.x = s.x;
        tr.ev = s.ev;
        tr.mem = sys.commit(tr.ev);
        scale = scale.cwiseMax(tr.x.cwiseAbs());
        ++res.steps;
        ++n.accepted;
        observe(Sample<State, typename System::Evaluation>{tr.t, h, tr.x, tr.ev});
    };
    double h = o.initial_step_s;
    int rejections = 0;
    const double end_tol = 1e-12 * std::max(1.0, std::abs(t1));
    const double max_steps = o.max_steps_factor * ((t1 - t0) / o.max_step_s + 1);
    while (t1 - tr.t > end_tol) {
        if (static_cast<double>(res.steps) > max_steps) {
            res.status = StepStatus::step_limit;
            break;
        }
        h = std::min({h, o.max_step_s, t1 - tr.t});
        const Trial s = try_step(h);
        if (!s.ok || s.err > 1.0) {
            ++n.rejected;
            if (++rejections > o.max_rejections) {
                res.status = s.ok ? StepStatus::step_limit : StepStatus::wall_newton_failed;
                break;
            }
            h = s.ok ? std::min(0.9 * h, pi.next(h, s.err)) : 0.25 * h;
            pi.rejected_last = true;
            continue;
        }
        rejections = 0;
        if (sys.mode(s.ev) != sys.mode(tr.ev) && h > o.event_time_tol_s) {
            // Bisect for the last step that keeps the mode; a failed trial counts as changed.
            double lo = 0.0, hi = h;
            Trial before;
            while (hi - lo > o.event_time_tol_s) {
                const double mid = 0.5 * (lo + hi);
                const Trial m = try_step(mid);
                if (m.ok && sys.mode(m.ev) == sys.mode(tr.ev)) { lo = mid; before = m; }
                else hi = mid;
            }
            ++n.events;
            if (lo > 0) accept(before, lo);
            const Trial cross = try_step(hi - lo);
            if (!cross.ok) { res.status = StepStatus::wall_newton_failed; break; }
            accept(cross, hi - lo);
            pi.rejected_last = false;
            continue;  // the step before the event, retried by the controller from here
        }
        const double next = pi.next(h, s.err);
        pi.err_old = std::max(s.err, 1e-4);
        pi.rejected_last = false;
        accept(s, h);
        h = next;
    }
    res.t_end = tr.t;
    if (counters) *counters = n;
    return res;
}

}  // namespace hxtube
