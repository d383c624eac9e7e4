// The time loop: owns nothing but the loop, calls the stepper and hands every accepted state to
// the observer (Boost.Odeint's integrate_n_steps). A Trajectory carries everything needed to
// continue later, possibly under another system (a stepped-sine sweep's next frequency).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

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

// How long before a run's start the wall is taken to have been undeformed. The paper does not
// say how the wall starts; a fixed time, not the step, makes every scheme and step solve the
// same initial-value problem, so that they converge to one answer (docs/MODEL.md).
inline constexpr double kStartWallAge_s = 1e-6;

// The initial state, the wall undeformed kStartWallAge_s before; evaluated twice so that the
// lagged scheme starts from a consistent acceleration.
template <class System>
Trajectory<System> start_trajectory(const System& sys, const typename System::State& x0, double t0) {
    Trajectory<System> tr;
    tr.x = x0;
    tr.mem = {};
    restart(sys, tr, t0, kStartWallAge_s);
    tr.mem = tr.mem.undeformed();  // keep only the acceleration just found
    restart(sys, tr, t0, kStartWallAge_s);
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

// Adaptive steps (Dopri5, PI control, events) that continue a trajectory, keeping the step,
// the controller and the error scales from one call to the next (a stepped sine runs one block
// of cycles a call). A step that fails (wall Newton, non-finite state) or misses the tolerance
// is retried shorter; a step whose end is in another discrete mode (System::mode) is cut back
// by bisection until the switch lies in a step of at most event_time_tol_s, which is then taken
// if it meets the tolerance (else shortened). The observer sees every accepted step.
template <class System>
class AdaptiveIntegrator {
public:
    using State = typename System::State;
    using Trial = typename Dopri5<System>::Trial;

    AdaptiveIntegrator(const System& sys, const AdaptiveOptions& o)
        : o_(o), h_(o.initial_step_s), scale_(sys.typical_scale()) {}

    const AdaptiveCounters& counters() const { return n_; }
    void count_evaluations(std::int64_t k) { n_.evaluations += k; }

    // From tr.t to t1 under `sys`.
    template <class Observer>
    IntegrateResult advance_to(const System& sys, Trajectory<System>& tr, double t1, Observer&& observe) {
        IntegrateResult res;
        scale_ = scale_.cwiseMax(tr.x.cwiseAbs());
        auto try_step = [&](double h) { return dp_.attempt(sys, tr.t, tr.x, tr.ev, tr.mem, h, scale_, o_.rtol, n_); };
        auto accept = [&](const Trial& s, double h) {
            tr.t = tr.t + h;
            tr.x = s.x;
            tr.ev = s.ev;
            tr.mem = sys.commit(tr.ev);
            scale_ = scale_.cwiseMax(tr.x.cwiseAbs());
            ++res.steps;
            ++n_.accepted;
            observe(Sample<State, typename System::Evaluation>{tr.t, h, tr.x, tr.ev});
        };
        int rejections = 0;
        const double end_tol = 1e-12 * std::max(1.0, std::abs(t1));
        const double max_steps = o_.max_steps_factor * ((t1 - tr.t) / o_.max_step_s + 1);
        while (t1 - tr.t > end_tol) {
            if (static_cast<double>(res.steps) > max_steps) {
                res.status = StepStatus::step_limit;
                break;
            }
            // A step cut short to land on t1 is not the controller's: its proposal stays for the
            // next call.
            const double h_free = std::min(h_, o_.max_step_s);
            const bool to_end = t1 - tr.t < h_free;
            const double h = to_end ? t1 - tr.t : h_free;
            // A step that time can barely resolve would be accepted with rates divided by ~0:
            // a force law the controller cannot get past is a failure, not a stall.
            if (!to_end && h < std::max(1e-6 * o_.event_time_tol_s, 64 * std::numeric_limits<double>::epsilon() * std::abs(tr.t))) {
                res.status = StepStatus::step_limit;
                break;
            }
            const Trial s = try_step(h);
            if (!s.ok || s.err > 1.0) {
                ++n_.rejected;
                if (++rejections > o_.max_rejections) {
                    res.status = s.ok ? StepStatus::step_limit : StepStatus::wall_newton_failed;
                    break;
                }
                h_ = s.ok ? std::min(0.9 * h, pi_.next(h, s.err)) : 0.25 * h;
                pi_.rejected_last = true;
                continue;
            }
            rejections = 0;
            if (sys.mode(s.ev) != sys.mode(tr.ev) && h > o_.event_time_tol_s) {
                // Bisect for the last step that keeps the mode; a trial that fails or misses the
                // tolerance counts as changed.
                double lo = 0.0, hi = h;
                Trial before;
                while (hi - lo > o_.event_time_tol_s) {
                    const double mid = 0.5 * (lo + hi);
                    const Trial m = try_step(mid);
                    if (m.ok && m.err <= 1.0 && sys.mode(m.ev) == sys.mode(tr.ev)) { lo = mid; before = m; }
                    else hi = mid;
                }
                ++n_.events;
                if (lo > 0) accept(before, lo);
                // The step onto the switch meets the tolerance like any other (a shorter one
                // that stops short of the switch is fine: the next step finds it again).
                double hc = hi - lo;
                Trial cross = try_step(hc);
                for (int k = 0; (!cross.ok || cross.err > 1.0) && k < o_.max_rejections; ++k) {
                    ++n_.rejected;
                    hc *= 0.25;
                    cross = try_step(hc);
                }
                if (!cross.ok || cross.err > 1.0) {
                    res.status = cross.ok ? StepStatus::step_limit : StepStatus::wall_newton_failed;
                    break;
                }
                accept(cross, hc);
                pi_.rejected_last = false;
                continue;  // the step before the event, retried by the controller from here
            }
            const double next = pi_.next(h, s.err);
            pi_.err_old = std::max(s.err, 1e-4);
            pi_.rejected_last = false;
            accept(s, h);
            if (!to_end) h_ = next;
        }
        res.t_end = tr.t;
        return res;
    }

private:
    Dopri5<System> dp_;
    AdaptiveOptions o_;
    PiController pi_;
    AdaptiveCounters n_;
    double h_;
    State scale_;
};

// Adaptive steps from t0 to t1 from the state x0 (see AdaptiveIntegrator).
template <class System, class Observer>
IntegrateResult integrate_adaptive(const System& sys, const typename System::State& x0, double t0, double t1,
                                   const AdaptiveOptions& o, Observer&& observe, AdaptiveCounters* counters = nullptr) {
    AdaptiveIntegrator<System> integrator(sys, o);
    Trajectory<System> tr = start_trajectory(sys, x0, t0);
    integrator.count_evaluations(2);
    observe(Sample<typename System::State, typename System::Evaluation>{t0, 0.0, tr.x, tr.ev});
    const IntegrateResult res = integrator.advance_to(sys, tr, t1, observe);
    if (counters) *counters = integrator.counters();
    return res;
}

}  // namespace hxtube
