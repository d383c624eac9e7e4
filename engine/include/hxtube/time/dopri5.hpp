// Dormand-Prince 5(4), first-same-as-last: the embedded Runge-Kutta stepper of the adaptive
// scheme (AdaptiveIntegrator), with its componentwise local error estimate. The fluid inertia
// is the exact added mass of every stage; the support memory is frozen over a step as for Rk4
// (docs/SCHEMES.md, "The schemes").
#pragma once

#include "hxtube/time/step_trial.hpp"

namespace hxtube {

template <class System>
class Dopri5 {
public:
    using State = typename System::State;
    using Memory = typename System::Memory;
    using Evaluation = typename System::Evaluation;

    static constexpr int order = 5;
    static constexpr int error_order = 4;  // the embedded solution's
    static constexpr bool has_error_estimate = true;

    StepTrial<System> attempt(const System& sys, double t, const State& x, const Evaluation& ev, const Memory& mem,
                              double h) const {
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
        StepTrial<System> out;
        const State& k1 = ev.dxdt;
        auto stage = [&](double c, const State& xs) {
            ++out.evaluations;
            return sys.evaluate(t + c * h, xs, mem, c * h);
        };
        const Evaluation s2 = stage(1.0 / 5, x + h * a21 * k1);
        const Evaluation s3 = stage(3.0 / 10, x + h * (a31 * k1 + a32 * s2.dxdt));
        const Evaluation s4 = stage(4.0 / 5, x + h * (a41 * k1 + a42 * s2.dxdt + a43 * s3.dxdt));
        const Evaluation s5 = stage(8.0 / 9, x + h * (a51 * k1 + a52 * s2.dxdt + a53 * s3.dxdt + a54 * s4.dxdt));
        const Evaluation s6 =
            stage(1.0, x + h * (a61 * k1 + a62 * s2.dxdt + a63 * s3.dxdt + a64 * s4.dxdt + a65 * s5.dxdt));
        out.status = first_failure(s2, s3, s4, s5, s6);
        if (!out.ok()) return out;
        out.x = x + h * (b1 * k1 + b3 * s3.dxdt + b4 * s4.dxdt + b5 * s5.dxdt + b6 * s6.dxdt);
        if (!out.x.allFinite()) {
            out.status = StepStatus::non_finite_state;
            return out;
        }
        out.ev = stage(1.0, out.x);
        out.status = out.ev.status();
        if (!out.ok()) return out;
        out.err = h * (e1 * k1 + e3 * s3.dxdt + e4 * s4.dxdt + e5 * s5.dxdt + e6 * s6.dxdt + e7 * out.ev.dxdt);
        return out;
    }
};

}  // namespace hxtube
