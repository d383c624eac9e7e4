#include "hxtube/core/step_status.hpp"

namespace hxtube {

const char* describe(StepStatus s) {
    switch (s) {
        case StepStatus::ok: return "ok";
        case StepStatus::wall_newton_failed: return "wall-deflection Newton iteration did not converge";
        case StepStatus::wall_left_behind:
            return "no wall balance: the film gap reached the diametral clearance 2 Cr because the deflected wall "
                   "recovers more slowly than the tube leaves it (Hunt-Crossley damping bounds its recovery near "
                   "1/(1.5 beta)), beyond eq. (9)'s shifted-hole film; on fixed steps also where too long a step let the "
                   "state run away: an adaptive scheme tells the two apart";
        case StepStatus::unstable_step:
            return "the fixed step is unstable here: dt times the stiffest rate of the forces (estimated from the "
                   "Runge-Kutta stages) exceeds RK4's stability limit 2.8, and the state ran away; shorten "
                   "integration.dt_s or use an adaptive integration.scheme (as the default is)";
        case StepStatus::non_finite_state: return "state became non-finite";
        case StepStatus::step_limit: return "step limit reached (an adaptive step far below the largest, or more fixed steps than can be counted)";
        case StepStatus::fluidelastic_runaway:
            // The key first: a results table keeps the first 96 bytes of a reason.
            return "fluidelastic runaway past flow.max_displacement_m at a node in the flow: the instability grew "
                   "with no support in reach to bound it";
        case StepStatus::interrupted: return "interrupted: a stop was requested (a signal) before the run ended";
    }
    return "unknown";
}

}  // namespace hxtube
