// The time loop: owns nothing but the loop, calls the stepper and hands every accepted state to
// the observer (Boost.Odeint's integrate_n_steps). A Trajectory carries everything needed to
// continue later, possibly under another system (a stepped-sine sweep's next frequency).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hxtube/core/invariant.hpp"
#include "hxtube/core/numerics.hpp"
#include "hxtube/core/stop_request.hpp"
#include "hxtube/time/initial_wall.hpp"
#include "hxtube/time/step_control.hpp"
#include "hxtube/time/step_trial.hpp"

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
    std::int64_t evaluations = 0;  // force evaluations
    // Adaptive steps only: trials that missed the tolerance or failed, and switches of the force
    // law located (each by its bisection's trials, which `evaluations` counts).
    std::int64_t rejected = 0, events = 0;
    // The largest StepTrial::h_rate that three accepted fixed steps in a row reached (0 for the
    // adaptive scheme, whose error control sets the step): above numerics::kRk4StabilityLimit
    // errors grew.
    double max_step_rate = 0;
};


// Why an adaptive run that reached its step limit stopped: a support whose film gap is at the
// shifted hole's end (SupportEval::at_shifted_hole_end) is the physical limit of eq. (9), the
// wall left behind; else the step limit itself.
template <class System>
StepStatus step_limit_cause(const System& sys, const typename System::Evaluation& ev) {
    if constexpr (requires { sys.supports(ev); })
        for (const auto& s : sys.supports(ev))
            if (s.at_shifted_hole_end) return StepStatus::wall_left_behind;
    return StepStatus::step_limit;
}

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

// Tells a system with a past of its own (a delayed load's history) that the trajectory's state
// is accepted; anything but ok ends the run there (a fluidelastic runaway, or a stop request).
template <class System>
StepStatus accepted(const System& sys, const Trajectory<System>& tr) {
    if (stop_requested()) return StepStatus::interrupted;
    if constexpr (requires { sys.accept(tr.t, tr.x); }) return sys.accept(tr.t, tr.x);
    else return StepStatus::ok;
}

// How long before a run's start the wall is taken to have been undeformed. The paper does not
// say how the wall starts; a fixed time, not the step, makes every scheme and step solve the
// same initial-value problem, so that they converge to one answer (docs/SCHEMES.md).
inline constexpr double kStartWallAge_s = 1e-6;

// The initial state with the wall as `wall` says: undeformed kStartWallAge_s before, or the
// balance at zero wall rates (an age of 0 holds the undeformed memory's zero rates).
// Evaluated twice so that the lagged scheme starts from a consistent acceleration.
template <class System>
Trajectory<System> start_trajectory(const System& sys, const typename System::State& x0, double t0,
                                    InitialWall wall = InitialWall::undeformed) {
    const double age = wall == InitialWall::quasi_static ? 0.0 : kStartWallAge_s;
    Trajectory<System> tr;
    tr.x = x0;
    tr.mem = {};
    restart(sys, tr, t0, age);
    tr.mem = tr.mem.undeformed();  // keep only the acceleration just found
    restart(sys, tr, t0, age);
    accepted(sys, tr);  // the start of the tube's past (a bound it breaks is reported after the first step)
    return tr;
}

// n steps of dt from the trajectory; the observer sees each accepted state (not the start).
template <class System, class Stepper, class Observer>
IntegrateResult advance(const System& sys, const Stepper& stepper, Trajectory<System>& tr,
                        std::int64_t n, double dt, Observer&& observe) {
    IntegrateResult res;
    const double t0 = tr.t;
    // The rates of the last two accepted steps (none yet: no bound). A rate is the run's when
    // three steps in a row reach it: a switch of the force law inside one step makes that
    // step's estimate grow like 1/dt, a stiff mode makes every step's large.
    double rate_2 = INFINITY, rate_1 = INFINITY;
    for (std::int64_t i = 0; i < n; ++i) {
        const StepTrial<System> s = stepper.attempt(sys, tr.t, tr.x, tr.ev, tr.mem, dt);
        res.status = s.status;
        const double sustained = std::min({rate_2, rate_1, s.h_rate});
        if (!s.ok()) {
            // A state running away on steps beyond the stability limit fails for the step's
            // sake (the last step before the failure or the failing one is enough: a run-away
            // may take only a step or two).
            if (std::max(i > 0 ? rate_1 : 0.0, s.h_rate) > numerics::kRk4StabilityLimit) res.status = StepStatus::unstable_step;
            break;
        }
        if (i >= 2) res.max_step_rate = std::max(res.max_step_rate, sustained);
        rate_2 = rate_1;
        rate_1 = s.h_rate;
        // Time from the step count, so long runs carry no accumulated rounding.
        tr.t = t0 + static_cast<double>(i + 1) * dt;
        tr.x = s.x;
        tr.ev = s.ev;
        tr.mem = sys.commit(tr.ev);
        const StepStatus a = accepted(sys, tr);
        res.evaluations += s.evaluations;
        observe(Sample<typename System::State, typename System::Evaluation>{tr.t, dt, tr.x, tr.ev});
        ++res.steps;
        if (a != StepStatus::ok) {
            res.status = a;
            break;
        }
    }
    res.t_end = tr.t;
    return res;
}

// Fixed steps of any stepper: from tr.t to t1 in a whole number of steps of about dt.
template <class System, class Stepper>
class FixedStepIntegrator {
public:
    explicit FixedStepIntegrator(double dt) : dt_(dt) { HXTUBE_INVARIANT(dt > 0, "a fixed step must be positive"); }
    template <class Observer>
    IntegrateResult advance_to(const System& sys, Trajectory<System>& tr, double t1, Observer&& observe) {
        const double steps = std::round((t1 - tr.t) / dt_);
        // More steps than an int64 counts is never a run to report as done.
        if (!(steps < 9.2e18)) {
            IntegrateResult r;
            r.status = StepStatus::step_limit;
            r.t_end = tr.t;
            return r;
        }
        const IntegrateResult r = advance(sys, stepper_, tr, static_cast<std::int64_t>(steps), dt_, observe);
        evaluations_ += r.evaluations;
        return r;
    }
    std::int64_t evaluations() const { return evaluations_; }

private:
    Stepper stepper_;
    double dt_;
    std::int64_t evaluations_ = 0;
};

// Where the discrete mode (System::mode) changes inside a trial step of length h from tr:
// bisection for the last step that keeps the mode (and has no StepTrial::stage_switch), until
// the switch lies in an interval of at most `tol`. A trial that fails or misses the tolerance
// counts as changed.
template <class System>
struct SwitchLocation {
    double lo = 0, hi = 0;          // the mode holds up to lo and has changed by hi
    StepTrial<System> before;       // the trial of length lo (when lo > 0)
};

// Whether trial m from tr keeps the discrete mode: at its end, and inside (StepTrial::stage_switch).
template <class System>
bool keeps_mode(const System& sys, const Trajectory<System>& tr, const StepTrial<System>& m) {
    return !m.stage_switch && sys.mode(m.ev) == sys.mode(tr.ev);
}

template <class System, class Attempt, class Accept>
SwitchLocation<System> locate_switch(const System& sys, const Trajectory<System>& tr, double h, double tol,
                                     Attempt&& attempt, Accept&& acceptable) {
    SwitchLocation<System> out;
    out.hi = h;
    while (out.hi - out.lo > tol) {
        const double mid = 0.5 * (out.lo + out.hi);
        if (mid <= out.lo || mid >= out.hi) break;  // no double between: as close as time resolves
        const StepTrial<System> m = attempt(mid);
        if (acceptable(m) && keeps_mode(sys, tr, m)) { out.lo = mid; out.before = m; }
        else out.hi = mid;
    }
    return out;
}

// Adaptive steps of an embedded stepper under an error controller that continue a
// trajectory, keeping the step, the controller and the error scales from one call to the next
// (a stepped sine runs one block of cycles a call). A step that fails (wall Newton, non-finite
// state) or misses the tolerance is retried shorter; a step whose end is in another discrete
// mode (System::mode), or that reports a switch inside (StepTrial::stage_switch), is cut back
// (locate_switch) until the switch lies in a step of at most event_time_tol_s, which is then
// taken if it meets the tolerance (else shortened). The observer sees every accepted step.
template <class System, class Stepper, class Controller = PiController>
class AdaptiveIntegrator {
    static_assert(Stepper::has_error_estimate, "an adaptive integrator needs a stepper with an error estimate");

public:
    using State = typename System::State;
    using Trial = StepTrial<System>;

    AdaptiveIntegrator(const System& sys, const AdaptiveOptions& o)
        : o_(o), controller_(Stepper::error_order), h_(o.initial_step_s), scale_(sys.typical_scale()) {
        HXTUBE_INVARIANT(o.max_step_s > 0 && o.initial_step_s > 0 && o.rtol > 0, "adaptive options must be positive");
    }

    const AdaptiveCounters& counters() const { return n_; }
    std::int64_t evaluations() const { return n_.evaluations; }

    // From tr.t to t1 under `sys`.
    template <class Observer>
    IntegrateResult advance_to(const System& sys, Trajectory<System>& tr, double t1, Observer&& observe) {
        IntegrateResult res;
        const AdaptiveCounters before = n_;
        scale_ = scale_.cwiseMax(tr.x.cwiseAbs());
        auto try_step = [&](double h) {
            Trial s = stepper_.attempt(sys, tr.t, tr.x, tr.ev, tr.mem, h);
            n_.evaluations += s.evaluations;
            last_error_ = scaled_error(sys, s, tr.x, scale_, o_.rtol);
            return s;
        };
        auto good = [&](const Trial& s) { return s.ok() && last_error_ <= 1.0; };
        auto accept = [&](const Trial& s, double h) { accept_step(sys, tr, s, h, res, observe); };
        int rejections = 0;
        // Why the step is as short as it is: failed trials shrank it (their reason ends the run
        // if it becomes too short), or the error control did.
        StepStatus shrunk_by = StepStatus::step_limit;
        const double end_tol = numerics::kEndTimeRelTol * std::max(1.0, std::abs(t1));
        const double max_steps = o_.max_steps_factor * ((t1 - tr.t) / o_.max_step_s + 1);
        while (res.status == StepStatus::ok && t1 - tr.t > end_tol) {
            if (static_cast<double>(res.steps) > max_steps) {
                res.status = StepStatus::step_limit;
                break;
            }
            // A step cut short to land on t1 is not the controller's: its proposal stays for the
            // next call.
            const double h_free = std::min(h_, o_.max_step_s);
            const bool to_end = t1 - tr.t < h_free;
            const double h = to_end ? t1 - tr.t : h_free;
            if (!to_end && h < shortest_step(tr.t)) {
                res.status = shrunk_by;
                break;
            }
            const Trial s = try_step(h);
            const double err = last_error_;
            if (!s.ok() || !std::isfinite(err) || err > 1.0) {
                res.status = reject(s, h, err, ++rejections, shrunk_by);
                if (res.status != StepStatus::ok) break;
                continue;
            }
            rejections = 0;
            shrunk_by = StepStatus::step_limit;
            if (!keeps_mode(sys, tr, s) && h > o_.event_time_tol_s) {
                // An accepted step's own status (accept_step) stands unless the switch failed.
                if (const StepStatus st = step_onto_switch(sys, tr, h, try_step, good, accept); st != StepStatus::ok) {
                    res.status = st;
                    break;
                }
                continue;  // the step before the event, retried by the controller from here
            }
            const double next = controller_.next(h, err);
            controller_.accepted(err);
            accept(s, h);
            if (!to_end) h_ = next;
        }
        if (res.status == StepStatus::step_limit) res.status = step_limit_cause(sys, tr.ev);
        res.t_end = tr.t;
        res.evaluations = n_.evaluations - before.evaluations;
        res.rejected = n_.rejected - before.rejected;
        res.events = n_.events - before.events;
        return res;
    }

private:
    // Trial s of length h as the trajectory's next step, committed and observed.
    template <class Observer>
    void accept_step(const System& sys, Trajectory<System>& tr, const Trial& s, double h, IntegrateResult& res,
                     Observer& observe) {
        tr.t = tr.t + h;
        tr.x = s.x;
        tr.ev = s.ev;
        tr.mem = sys.commit(tr.ev);
        if (const StepStatus a = accepted(sys, tr); a != StepStatus::ok) res.status = a;  // ends the loop
        scale_ = scale_.cwiseMax(tr.x.cwiseAbs());
        ++res.steps;
        ++n_.accepted;
        observe(Sample<State, typename System::Evaluation>{tr.t, h, tr.x, tr.ev});
    }
    // A trial of length h that failed or missed the tolerance, the `rejections`-th in a row: the
    // next one shorter, and shrunk_by why. Returns why the run ends once there are too many, or ok.
    StepStatus reject(const Trial& s, double h, double err, int rejections, StepStatus& shrunk_by) {
        const bool failed = !s.ok() || !std::isfinite(err);
        ++n_.rejected;
        if (rejections > o_.max_rejections) return failed ? failure_of(s) : StepStatus::step_limit;
        h_ = failed ? numerics::kFailedStepShrink * h : std::min(0.9 * h, controller_.next(h, err));
        shrunk_by = failed ? failure_of(s) : StepStatus::step_limit;
        controller_.rejected();
        return StepStatus::ok;
    }
    // A step of length h from tr whose end is in another mode: the step before the switch
    // (locate_switch) accepted, then the step onto it, which meets the tolerance like any other
    // (a shorter one that stops short of the switch is fine: the next step finds it again).
    // Returns why the step onto it could not be taken, or ok.
    template <class TryStep, class Good, class Accept>
    StepStatus step_onto_switch(const System& sys, const Trajectory<System>& tr, double h, TryStep& try_step, Good& good,
                                Accept& accept) {
        const auto at = locate_switch(sys, tr, h, o_.event_time_tol_s, try_step, good);
        ++n_.events;
        if (at.lo > 0) accept(at.before, at.lo);
        double hc = at.hi - at.lo;
        Trial cross = try_step(hc);
        for (int k = 0; !good(cross) && k < o_.max_rejections; ++k) {
            ++n_.rejected;
            hc *= numerics::kFailedStepShrink;
            cross = try_step(hc);
        }
        if (!good(cross)) return cross.ok() && std::isfinite(last_error_) ? StepStatus::step_limit : failure_of(cross);
        accept(cross, hc);
        controller_.rejected_last = false;
        return StepStatus::ok;
    }
    // A step that time can barely resolve would be accepted with rates divided by ~0: a force
    // law the controller cannot get past is a failure, not a stall.
    double shortest_step(double t) const {
        return std::max(numerics::kShortestStepOfEventTol * o_.event_time_tol_s,
                        numerics::kShortestStepUlps * std::numeric_limits<double>::epsilon() * std::abs(t));
    }
    // Why a failed trial failed. One whose evaluations succeeded fails only by a non-finite error
    // norm, whose source is the wall deflection's error: it counts as the wall balance's failure.
    static StepStatus failure_of(const Trial& s) {
        return s.status == StepStatus::ok ? StepStatus::wall_newton_failed : s.status;
    }

    Stepper stepper_;
    AdaptiveOptions o_;
    Controller controller_;
    AdaptiveCounters n_;
    double h_;
    State scale_;
    double last_error_ = 0;  // scaled error of the last trial
};

// From x0 at t0 to t1 with any integrator; the observer sees the start and every accepted step.
template <class System, class Integrator, class Observer>
IntegrateResult integrate(const System& sys, Integrator& integrator, const typename System::State& x0, double t0,
                          double t1, Observer&& observe, InitialWall wall = InitialWall::undeformed) {
    Trajectory<System> tr = start_trajectory(sys, x0, t0, wall);
    observe(Sample<typename System::State, typename System::Evaluation>{t0, 0.0, tr.x, tr.ev});
    IntegrateResult res = integrator.advance_to(sys, tr, t1, observe);
    res.evaluations += numerics::kStartEvaluations;
    return res;
}

// Fixed steps of `stepper` from t0 to t1 (tests, benchmarks).
template <class System, class Stepper, class Observer>
IntegrateResult integrate_const(const System& sys, const Stepper&, const typename System::State& x0, double t0,
                                double t1, double dt, Observer&& observe) {
    FixedStepIntegrator<System, Stepper> integrator(dt);
    return integrate(sys, integrator, x0, t0, t1, observe);
}

}  // namespace hxtube
