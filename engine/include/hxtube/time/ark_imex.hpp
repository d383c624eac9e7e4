// Additive Runge-Kutta ARK4(3)6L[2]SA (Kennedy & Carpenter, Appl. Numer. Math. 44, 2003): the
// tube explicitly, the support walls implicitly, in one step (docs/SCHEMES.md, "The wall as an
// integrated state").
//
// The wall balance eq. (9) is a stiff ODE in the film deflection X (its relaxation K / C_film
// reaches 1e10 1/s near the centre), second order with the film's added mass: the other
// schemes take its rates by differences from the memory (first order or BDF2), outside the
// Runge-Kutta stages. Here the walls are part of the solution: (X, X') is advanced by the
// stiffly accurate, L-stable ESDIRK half of the pair, each stage solving the balance for its X
// with X' = (X - base) / (gamma h) and X'' = (X' - base') / (gamma h) (the same bracketed
// Newton iteration, on a stage memory shifted by the earlier stages' increments), while the
// tube takes the explicit half with the stage forces. Both halves share the weights b and the
// embedded weights d, so the tube's and the walls' local errors come from the same stages, and
// the controller sees the wall's real error, not an estimate from the memory. The step reports
// a wall's suction cap turning on or off in any stage or at its end (StepTrial::stage_switch),
// which the integrator locates: a wall that reaches its cap and leaves it within one step
// loses its inertia and stops there, which the error estimate does not see (docs/SCHEMES.md, "A
// switch inside a step").
//
// The first stage is the evaluation at the step's start (ESDIRK: explicit). That evaluation
// takes the walls as integrated (the last stage's X and X', no balance solved) with the
// acceleration X'' that balances them at the new tube state, so that the force on the tube
// stays the wall's from one step to the next; where none can (no added mass, the suction cap)
// the last stage's X''.
#pragma once

#include <array>
#include <cmath>

#include "hxtube/physics/support.hpp"
#include "hxtube/time/step_trial.hpp"

namespace hxtube {

template <class System>
class ArkImex {
public:
    using State = typename System::State;
    using Memory = typename System::Memory;
    using Evaluation = typename System::Evaluation;

    static constexpr int order = 4;
    static constexpr int error_order = 3;  // the embedded solution's
    static constexpr bool has_error_estimate = true;

    StepTrial<System> attempt(const System& sys, double t, const State& x, const Evaluation& ev, const Memory& mem,
                              double h) const {
        StepTrial<System> out;
        Stages st;
        st.walls = static_cast<int>(sys.supports(ev).size());
        record(sys, st, 0, ev);
        for (int i = 1; i < kStages; ++i) {
            State xi = x;
            for (int l = 0; l < i; ++l) xi += (h * kAe[i][l]) * st.k[l];
            const Evaluation e = sys.evaluate(t + kC[i] * h, xi, shifted(sys, mem, st, kAi[i], i, false, h), kGamma * h);
            ++out.evaluations;
            if (e.status() != StepStatus::ok) {
                out.status = e.status();
                return out;
            }
            record(sys, st, i, e);
            out.stage_switch = out.stage_switch || cap_switched(sys, e, ev, st.walls);
        }
        out.x = x;
        State err = State::Zero(x.size());
        for (int l = 0; l < kStages; ++l) {
            out.x += (h * kB[l]) * st.k[l];
            err += (h * (kB[l] - kD[l])) * st.k[l];
        }
        if (!out.x.allFinite()) {
            out.status = StepStatus::non_finite_state;
            return out;
        }
        // Stiffly accurate: the walls' end values are the last stage's, X_n + h sum b_j X'_j.
        out.ev = sys.evaluate(t + h, out.x, shifted(sys, mem, st, kB, kStages, true, h), 0.0);
        ++out.evaluations;
        out.status = out.ev.status();
        out.stage_switch = out.stage_switch || cap_switched(sys, out.ev, ev, st.walls);
        out.err = err;
        auto es = sys.supports(out.ev);
        for (int j = 0; j < st.walls; ++j) {
            double e = 0;
            for (int l = 0; l < kStages; ++l) e += (kB[l] - kD[l]) * st.w[l][j].X;
            es[j].Xw_film_error = std::abs(h * e);
        }
        return out;
    }

private:
    struct Wall { double X, V; };
    static constexpr int kStages = 6;
    static constexpr int kMaxWalls = kMaxSupports;
    // Each stage's state derivative and wall rates (X', X'') per support, in the sense of the
    // memory's normal.
    struct Stages {
        std::array<State, kStages> k;
        std::array<std::array<Wall, kMaxWalls>, kStages> w{};
        std::array<std::array<double, kMaxWalls>, kStages> slope{};  // each solve's dR/dq
        int walls = 0;
    };

    // A stage's carry turns its rates back to the memory's normal; the step's start is where the
    // memory was taken (its carry is from the memory before).
    static void record(const System& sys, Stages& st, int i, const Evaluation& e) {
        st.k[i] = e.dxdt;
        const auto s = sys.supports(e);
        for (int j = 0; j < st.walls; ++j) {
            const double c = i > 0 ? s[j].carry : 1.0;
            st.w[i][j] = {c * s[j].Xw_film_dot, c * s[j].Xw_film_ddot};
            st.slope[i][j] = s[j].wall_slope;
        }
    }

    // A wall whose suction cap turned on or off since the step's start (ev): the walls' law is
    // this stepper's to integrate, in contact too (the balance carried through it), where
    // System::mode does not follow it.
    static bool cap_switched(const System& sys, const Evaluation& e, const Evaluation& ev, int walls) {
        const auto s = sys.supports(e), s0 = sys.supports(ev);
        for (int j = 0; j < walls; ++j)
            if (s[j].film_capped != s0[j].film_capped) return true;
        return false;
    }

    // The memory with the walls advanced by h sum_j a_ij w_j over the first `stages` stages: the
    // stage's base, or with `given` the step's end.
    static Memory shifted(const System& sys, const Memory& mem, const Stages& st, const double* a, int stages, bool given,
                          double h) {
        Memory m = mem;
        auto ms = sys.supports(m);
        for (int j = 0; j < st.walls; ++j) {
            Wall d{0, 0};
            for (int l = 0; l < stages; ++l) {
                d.X += a[l] * st.w[l][j].X;
                d.V += a[l] * st.w[l][j].V;
            }
            ms[j].stage_dX = h * d.X;
            ms[j].stage_dV = h * d.V;
            ms[j].wall_given = given;
            ms[j].given_ddot = given ? st.w[kStages - 1][j].V : 0.0;
            // The stage before: its X'' (the step's start's balancing one for the first stage)
            // and, from the second stage on, its solve's slope.
            ms[j].hinted = !given;
            ms[j].hint_ddot = st.w[stages - 1][j].V;
            ms[j].hint_slope = stages > 1 ? st.slope[stages - 1][j] : 0.0;
        }
        return m;
    }

    static constexpr double kGamma = 0.25;
    static constexpr double kC[kStages] = {0.0, 1.0 / 2, 83.0 / 250, 31.0 / 50, 17.0 / 20, 1.0};
    // The explicit half (ERK).
    static constexpr double kAe[kStages][kStages] = {
        {},
        {1.0 / 2},
        {13861.0 / 62500, 6889.0 / 62500},
        {-116923316275.0 / 2393684061468, -2731218467317.0 / 15368042101831, 9408046702089.0 / 11113171139209},
        {-451086348788.0 / 2902428689909, -2682348792572.0 / 7519795681897, 12662868775082.0 / 11960479115383,
         3355817975965.0 / 11060851509271},
        {647845179188.0 / 3216320057751, 73281519250.0 / 8382639484533, 552539513391.0 / 3454668386233,
         3354512671639.0 / 8306763924573, 4040.0 / 17871},
    };
    // The implicit half (ESDIRK) below its diagonal gamma; its last row is kB.
    static constexpr double kAi[kStages][kStages] = {
        {},
        {1.0 / 4},
        {8611.0 / 62500, -1743.0 / 31250},
        {5012029.0 / 34652500, -654441.0 / 2922500, 174375.0 / 388108},
        {15267082809.0 / 155376265600, -71443401.0 / 120774400, 730878875.0 / 902184768, 2285395.0 / 8070912},
        {82889.0 / 524892, 0.0, 15625.0 / 83664, 69875.0 / 102672, -2260.0 / 8211},
    };
    static constexpr double kB[kStages] = {82889.0 / 524892, 0.0, 15625.0 / 83664, 69875.0 / 102672, -2260.0 / 8211,
                                           1.0 / 4};
    static constexpr double kD[kStages] = {4586570599.0 / 29645900160, 0.0, 178811875.0 / 945068544,
                                           814220225.0 / 1159782912, -3700637.0 / 11593932, 61727.0 / 225920};
};

}  // namespace hxtube
