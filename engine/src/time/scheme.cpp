#include "hxtube/time/scheme.hpp"

#include <algorithm>
#include <cmath>

#include "hxtube/core/invariant.hpp"

namespace hxtube {

const std::vector<SchemeTraits>& schemes() {
    // Default steps: 1 us resolves Case 1's contact for RK4 (w dt = 0.008); 8 us is the adaptive
    // scheme's largest step in the work-precision measurements (docs/PERFORMANCE.md).
    // The RK4 schemes converge at first order here (backward-differenced wall rates and
    // stepped-over switches, docs/PERFORMANCE.md), so m(dt) errs by about 2 |m(dt) - m(dt/2)|;
    // the adaptive scheme's error is about proportional to rtol: |m(rtol) - m(rtol/10)| / 0.9.
    // The IMEX scheme's steps are mostly its largest step, so its second run halves that too.
    static const std::vector<SchemeTraits> s = [] {
        std::vector<SchemeTraits> rows{
            {.scheme = Scheme::rk4_added_mass, .name = "rk4_added_mass",
             .description = "fixed-step RK4, the film's added mass solved with the tube's response",
             .stepping = Stepping::fixed_rk4, .default_dt_s = 1e-6, .inertia = InertiaScheme::exact_added_mass,
             .wall_rate = WallRate::backward_difference, .refine_dt = 0.5, .refine_rtol = 1.0, .error_factor = 2.0},
            {.scheme = Scheme::rk4_lagged, .name = "rk4_lagged",
             .description = "fixed-step RK4 with the previous step's acceleration, the paper's eq. (20)",
             .stepping = Stepping::fixed_rk4, .default_dt_s = 1e-6, .inertia = InertiaScheme::lagged,
             .wall_rate = WallRate::backward_difference, .refine_dt = 0.5, .refine_rtol = 1.0, .error_factor = 2.0,
             .paper = true},
            {.scheme = Scheme::dopri5_events, .name = "dopri5_events",
             .description = "adaptive Dormand-Prince 5(4) with located events and second-order wall rates",
             .stepping = Stepping::embedded_explicit, .default_dt_s = 8e-6, .inertia = InertiaScheme::exact_added_mass,
             .wall_rate = WallRate::bdf2, .refine_dt = 1.0, .refine_rtol = 0.1, .error_factor = 1.0 / 0.9,
             .reference = true},
            {.scheme = Scheme::ark4_imex_events, .name = "ark4_imex_events",
             .description = "adaptive additive Runge-Kutta 4(3), the walls' deflections integrated with the tube "
                            "(stiff stages)",
             .stepping = Stepping::imex, .default_dt_s = 8e-6, .inertia = InertiaScheme::exact_added_mass,
             .wall_rate = WallRate::backward_difference, .refine_dt = 0.5, .refine_rtol = 0.1,
             .error_factor = 1.0 / 0.9},
        };
        for (SchemeTraits& t : rows) t.adaptive = t.stepping != Stepping::fixed_rk4;
        return rows;
    }();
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
