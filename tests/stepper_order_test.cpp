// Every stepper's measured order of convergence equals its declared order on a smooth problem
// with a known solution (as Boost.Odeint tests its steppers), and the adaptive integrator's
// error follows its tolerance. The problem is a forced linear oscillator, so that the stages'
// time offsets are exercised too: x'' + w^2 x = cos(W t), x(0) = x'(0) = 0, whose solution is
// x(t) = (cos W t - cos w t) / (w^2 - W^2).
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <span>

#include "hxtube/time/integrator.hpp"

using namespace hxtube;

namespace {

constexpr double kW = 2 * 3.141592653589793, kForcing = 3.0;

// The smallest System: no support, no memory, one mode.
struct ForcedOscillator {
    using State = Eigen::Vector2d;
    struct Memory {
        Memory undeformed() const { return {}; }
    };
    struct Evaluation {
        State dxdt = State::Zero();
        StepStatus status() const { return StepStatus::ok; }
    };
    Evaluation evaluate(double t, const State& x, const Memory&, double) const {
        return {State(x[1], std::cos(kForcing * t) - kW * kW * x[0])};
    }
    static Memory commit(const Evaluation&) { return {}; }
    // No support: nothing for the IMEX scheme to integrate implicitly.
    static std::span<const SupportEval> supports(const Evaluation&) { return {}; }
    static std::span<SupportEval> supports(Evaluation&) { return {}; }
    static std::span<SupportMemory> supports(Memory&) { return {}; }
    unsigned mode(const Evaluation&) const { return 0; }
    double wall_error(const Evaluation&) const { return 0; }
    State typical_scale() const { return State(1.0 / (kW * kW), 1.0 / kW); }
};

double exact(double t) { return (std::cos(kForcing * t) - std::cos(kW * t)) / (kW * kW - kForcing * kForcing); }

// Not a whole number of periods, where the phase error of the free part would cancel.
constexpr double kEnd = 1.7;

template <class Integrator>
double end_error(Integrator integrator) {
    const ForcedOscillator sys;
    double x_end = NAN;
    const IntegrateResult r = integrate(sys, integrator, ForcedOscillator::State::Zero(), 0.0, kEnd,
                                        [&](const auto& s) { x_end = s.x[0]; });
    REQUIRE(r.status == StepStatus::ok);
    REQUIRE(r.t_end == test::approx(kEnd));
    return std::abs(x_end - exact(kEnd));
}

template <class Stepper>
double measured_order() {
    // Steps small enough for the asymptotic range, large enough that rounding stays far below.
    const double e1 = end_error(FixedStepIntegrator<ForcedOscillator, Stepper>(kEnd / 160));
    const double e2 = end_error(FixedStepIntegrator<ForcedOscillator, Stepper>(kEnd / 320));
    return std::log2(e1 / e2);
}

}  // namespace

TEST_CASE("each stepper converges at its declared order") {
    const double rk4 = measured_order<Rk4<ForcedOscillator>>();
    MESSAGE("measured orders: RK4 ", rk4);
    CHECK(std::abs(rk4 - Rk4<ForcedOscillator>::order) < 0.25);
    const double dp = measured_order<Dopri5<ForcedOscillator>>();
    MESSAGE("measured orders: Dormand-Prince ", dp);
    CHECK(std::abs(dp - Dopri5<ForcedOscillator>::order) < 0.25);
    const double ark = measured_order<ArkImex<ForcedOscillator>>();
    MESSAGE("measured orders: ARK4(3)6L explicit half ", ark);
    CHECK(std::abs(ark - ArkImex<ForcedOscillator>::order) < 0.25);
}

TEST_CASE("RK4 measures dt times the system's rate from its stages (a linear oscillator: w dt)") {
    // In the oscillator's own scales (1/w^2, 1/w) its Jacobian is w times a rotation, so the
    // ratio of the stages' differences is w whatever the state; the forcing cancels (both
    // stages at t + dt/2).
    const ForcedOscillator sys;
    for (const double dt : {1e-3, 0.05, 0.6}) {
        ForcedOscillator::Memory mem;
        const ForcedOscillator::State x(0.01, -0.3);
        const auto ev = sys.evaluate(0.2, x, mem, 0.0);
        const auto s = Rk4<ForcedOscillator>().attempt(sys, 0.2, x, ev, mem, dt);
        CHECK(s.h_rate == test::approx(kW * dt).epsilon(1e-9));
    }
}

TEST_CASE("the adaptive integrator's error follows its tolerance") {
    const ForcedOscillator sys;
    auto error_at = [&](double rtol) {
        AdaptiveOptions o;
        o.rtol = rtol;
        o.max_step_s = 0.1;
        return end_error(AdaptiveIntegrator<ForcedOscillator, Dopri5<ForcedOscillator>>(sys, o));
    };
    const double e6 = error_at(1e-6), e8 = error_at(1e-8), e10 = error_at(1e-10);
    // About proportional to rtol (a 5(4) pair with local extrapolation): two decades of rtol
    // give between one and three decades of error, and the error stays near the tolerance.
    CHECK(e6 / e8 > 10);
    CHECK(e6 / e8 < 1000);
    CHECK(e8 / e10 > 10);
    CHECK(e8 / e10 < 1000);
    CHECK(e8 < 1e-8 * 100 * sys.typical_scale()[0]);
}

TEST_CASE("every scheme is found by its name and the factory builds its integrator") {
    const ForcedOscillator sys;
    for (const SchemeTraits& t : schemes()) {
        CAPTURE(t.name);
        REQUIRE(find_scheme(t.name) == &t);
        CHECK(&traits(t.scheme) == &t);
        IntegrationParams p;
        p.scheme = t.scheme;
        p.dt_s = kEnd / 400;
        p.duration_s = kEnd;
        double x_end = NAN;
        const IntegrateResult r = integrate_run(sys, ForcedOscillator::State::Zero(), p, [&](const auto& s) { x_end = s.x[0]; });
        CHECK(r.status == StepStatus::ok);
        CHECK(x_end == test::approx(exact(kEnd)).epsilon(1e-6));
        // A refined run is tighter in the scheme's own setting.
        const IntegrationParams f = refined(p);
        CHECK((t.adaptive ? f.rtol < p.rtol : f.dt_s < p.dt_s));
    }
    CHECK(find_scheme("euler") == nullptr);
}
