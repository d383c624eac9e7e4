// Classical fixed-step fourth-order Runge-Kutta, as in the paper (section 4.2).
//
// The support memory (wall deflection, contact onset, lagged acceleration) is frozen over a step
// and every stage sees the time since it was accepted, so the backward-difference wall rates of
// section 4.1 are taken over the stage offset. The evaluation at the new state is the first stage
// of the next step (first-same-as-last), so a step costs four force evaluations.
#pragma once

namespace hxtube {

enum class StepStatus { ok, wall_newton_failed, non_finite_state, step_limit };

const char* describe(StepStatus s);

template <class System>
class Rk4 {
public:
    using State = typename System::State;
    using Memory = typename System::Memory;
    using Evaluation = typename System::Evaluation;

    // Advances (t, x) by dt. `ev` holds the evaluation at (t, x) and is replaced by the one at
    // the new state; `mem` is replaced by the memory committed from it. On failure nothing moves.
    StepStatus do_step(const System& sys, double& t, State& x, Evaluation& ev, Memory& mem,
                       double dt) const {
        const double h2 = 0.5 * dt;
        const Evaluation e2 = sys.evaluate(t + h2, x + h2 * ev.dxdt, mem, h2);
        const Evaluation e3 = sys.evaluate(t + h2, x + h2 * e2.dxdt, mem, h2);
        const Evaluation e4 = sys.evaluate(t + dt, x + dt * e3.dxdt, mem, dt);
        const State next = x + (dt / 6.0) * (ev.dxdt + 2.0 * (e2.dxdt + e3.dxdt) + e4.dxdt);
        const Evaluation e5 = sys.evaluate(t + dt, next, mem, dt);
        if (!(e2.ok() && e3.ok() && e4.ok() && e5.ok()))
            return StepStatus::wall_newton_failed;
        if (!next.allFinite()) return StepStatus::non_finite_state;
        t += dt;
        x = next;
        ev = e5;
        mem = sys.commit(ev);
        return StepStatus::ok;
    }

    static constexpr int evaluations_per_step = 4;
};

}  // namespace hxtube
