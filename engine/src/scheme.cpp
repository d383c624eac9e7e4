#include "hxtube/scheme.hpp"

#include <algorithm>
#include <cmath>

#include "hxtube/invariant.hpp"

namespace hxtube {

const std::vector<SchemeTraits>& schemes() {
    // Default steps: 1 us resolves Case 1's contact for RK4 (w dt = 0.008); 8 us is the adaptive
    // scheme's largest step in the work-precision measurements (docs/PERFORMANCE.md).
    // The RK4 schemes converge at first order here (backward-differenced wall rates and
    // stepped-over switches, docs/PERFORMANCE.md), so m(dt) errs by about 2 |m(dt) - m(dt/2)|;
    // the adaptive scheme's error is about proportional to rtol: |m(rtol) - m(rtol/10)| / 0.9.
    // The IMEX scheme's steps are mostly its largest step, so its second run halves that too.
    static const std::vector<SchemeTraits> s{
        {Scheme::rk4_added_mass, "rk4_added_mass", "fixed-step RK4, the film's added mass solved with the tube's response",
         false, 1e-6, InertiaScheme::exact_added_mass, WallRate::backward_difference, 0.5, 1.0, 2.0},
        {Scheme::rk4_lagged, "rk4_lagged", "fixed-step RK4 with the previous step's acceleration, the paper's eq. (20)",
         false, 1e-6, InertiaScheme::lagged, WallRate::backward_difference, 0.5, 1.0, 2.0},
        {Scheme::dopri5_events, "dopri5_events",
         "adaptive Dormand-Prince 5(4) with located events and second-order wall rates", true, 8e-6,
         InertiaScheme::exact_added_mass, WallRate::bdf2, 1.0, 0.1, 1.0 / 0.9},
        {Scheme::ark4_imex_events, "ark4_imex_events",
         "adaptive additive Runge-Kutta 4(3), the walls' deflections integrated with the tube (stiff stages)", true,
         8e-6, InertiaScheme::exact_added_mass, WallRate::backward_difference, 0.5, 0.1, 1.0 / 0.9},
    };
    return s;
}

const SchemeTraits& traits(Scheme s) {
    for (const SchemeTraits& t : schemes())
        if (t.scheme == s) return t;
    HXTUBE_INVARIANT(false, "every scheme has traits");
    return schemes().front();
}

const SchemeTraits* find_scheme(const std::string& name) {
    for (const SchemeTraits& t : schemes())
        if (name == t.name) return &t;
    return nullptr;
}

double planned_steps(const IntegrationParams& p) { return std::ceil(p.duration_s / p.dt_s); }

IntegrationParams refined(const IntegrationParams& p) {
    const SchemeTraits& t = traits(p.scheme);
    IntegrationParams r = p;
    r.dt_s *= t.refine_dt;
    r.rtol *= t.refine_rtol;
    return r;
}

AdaptiveOptions adaptive_options(const IntegrationParams& p) {
    AdaptiveOptions o;
    o.rtol = p.rtol;
    o.max_step_s = p.dt_s;
    o.initial_step_s = std::min(p.dt_s, 1e-6);
    o.event_time_tol_s = p.event_time_tol_s;
    return o;
}

}  // namespace hxtube
