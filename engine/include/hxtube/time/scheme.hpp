// The integration schemes a run can choose and what each declares (docs/ARCHITECTURE.md, "Add
// an integrator"): its name, whether it adapts its step, what the force model must do for it
// (wall-rate formula, fluid inertia), and how an error estimate tightens it. The table in
// scheme.cpp is the one place a scheme is known by name.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "hxtube/physics/support.hpp"
#include "hxtube/time/initial_wall.hpp"
#include "hxtube/time/step_control.hpp"

namespace hxtube {

enum class Scheme {
    rk4_added_mass,  // RK4 with the fluid inertia solved exactly with the tube's acceleration
    rk4_lagged,      // the paper's eq. (20): RK4 with the previous step's acceleration
    dopri5_events,   // adaptive Dormand-Prince 5(4), exact added mass, located events
    ark4_imex_events // adaptive additive Runge-Kutta 4(3): the walls integrated implicitly
};

// The default: the IMEX scheme, whose error estimate sees the walls' error as well as the
// tube's, so that it holds where the other schemes' do not (docs/SCHEMES.md, "Why it is the default").
struct IntegrationParams {
    Scheme scheme = Scheme::ark4_imex_events;
    double dt_s = 8e-6;          // the step; the largest step of the adaptive scheme
    double duration_s = 0.03;
    double rtol = 1e-7;          // adaptive scheme: local error per step, relative
    double event_time_tol_s = 1e-9;
    InitialWall initial_wall = InitialWall::undeformed;
};

// The stepper a scheme runs on, which chooses the integrator's type (integrator.hpp).
enum class Stepping {
    fixed_rk4,          // classical RK4 on fixed steps (Rk4)
    embedded_explicit,  // an explicit pair with an embedded error estimate, adaptive (Dopri5)
    imex                // additive Runge-Kutta, the walls implicit and the tube explicit, adaptive (ArkImex)
};

struct SchemeTraits {
    Scheme scheme;
    const char* name;         // as in the config's integration.scheme
    const char* description;
    Stepping stepping;
    bool adaptive = false;    // not fixed_rk4 (set from stepping): steps chosen by an error controller (rtol); dt_s its largest step
    double default_dt_s;      // dt_s when the config does not set it
    InertiaScheme inertia;    // how the support treats the film's added mass
    WallRate wall_rate;       // the wall-rate formula the support uses (its order matches the scheme's)
    // An error estimate runs the point again with dt_s x refine_dt and rtol x refine_rtol; the
    // first run's error is about error_factor |m_1 - m_2| (docs/SWEEPS.md).
    double refine_dt, refine_rtol, error_factor;
    // The benchmarks' roles: the paper's own scheme (eq. (20)), whose speed-ups they report, and
    // the converged reference they measure errors against (the fifth-order pair).
    bool paper = false, reference = false;
};

// Every scheme, in the order the docs list them.
const std::vector<SchemeTraits>& schemes();
const SchemeTraits& traits(Scheme s);
// Null when no scheme has that name.
const SchemeTraits* find_scheme(const std::string& name);

// The settings of an error estimate's second run.
IntegrationParams refined(const IntegrationParams& p);
// The estimated error of a metric from a run of `scheme` (`coarse`) and its refined() run (`fine`).
inline double estimated_error(Scheme scheme, double coarse, double fine) {
    return traits(scheme).error_factor * std::abs(coarse - fine);
}
// The adaptive integrator's options from the run's settings.
AdaptiveOptions adaptive_options(const IntegrationParams& p);

// The steps these settings imply for one run: exact for fixed steps, a lower bound for an
// adaptive scheme (dt_s is its largest step). A double: duration / dt of hostile settings
// overflows any integer.
double planned_steps(const IntegrationParams& p);

}  // namespace hxtube
