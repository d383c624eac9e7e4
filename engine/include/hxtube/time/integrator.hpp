// The factory: the integrator a run's settings choose, as one type with one interface
// (advance_to, evaluations) whatever the scheme.
#pragma once

#include <variant>

#include "hxtube/core/invariant.hpp"
#include "hxtube/time/ark_imex.hpp"
#include "hxtube/time/dopri5.hpp"
#include "hxtube/time/integrate.hpp"
#include "hxtube/time/rk4.hpp"
#include "hxtube/time/scheme.hpp"

namespace hxtube {

template <class System>
class Integrator {
public:
    using Fixed = FixedStepIntegrator<System, Rk4<System>>;
    using Adaptive = AdaptiveIntegrator<System, Dopri5<System>, PiController>;
    using AdaptiveImex = AdaptiveIntegrator<System, ArkImex<System>, PiController>;

    template <class I>
    explicit Integrator(I i) : v_(std::move(i)) {}

    template <class Observer>
    IntegrateResult advance_to(const System& sys, Trajectory<System>& tr, double t1, Observer&& observe) {
        return std::visit([&](auto& i) { return i.advance_to(sys, tr, t1, observe); }, v_);
    }
    std::int64_t evaluations() const {
        return std::visit([](const auto& i) { return i.evaluations(); }, v_);
    }

private:
    std::variant<Fixed, Adaptive, AdaptiveImex> v_;
};

// The integrator of the scheme's stepper (SchemeTraits::stepping). `fixed_dt` is the step of a
// fixed-step scheme (a stepped sine fits it to the period); an adaptive scheme takes its largest
// step and tolerance from `p`.
template <class System>
Integrator<System> make_integrator(const System& sys, const IntegrationParams& p, double fixed_dt) {
    using I = Integrator<System>;
    switch (traits(p.scheme).stepping) {
        case Stepping::fixed_rk4: return I(typename I::Fixed(fixed_dt));
        case Stepping::embedded_explicit: return I(typename I::Adaptive(sys, adaptive_options(p)));
        case Stepping::imex: return I(typename I::AdaptiveImex(sys, adaptive_options(p)));
    }
    HXTUBE_INVARIANT(false, "every stepping has an integrator");
    return I(typename I::Fixed(fixed_dt));
}

// A whole run of a tube from x0 at t = 0 with the run's scheme.
template <class System, class Observer>
IntegrateResult integrate_run(const System& sys, const typename System::State& x0, const IntegrationParams& p,
                              Observer&& observe) {
    Integrator<System> integrator = make_integrator(sys, p, p.dt_s);
    return integrate(sys, integrator, x0, 0.0, p.duration_s, observe, p.initial_wall);
}

}  // namespace hxtube
