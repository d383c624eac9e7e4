#include "hxtube/step_trial.hpp"

namespace hxtube {

const char* describe(StepStatus s) {
    switch (s) {
        case StepStatus::ok: return "ok";
        case StepStatus::wall_newton_failed: return "wall-deflection Newton iteration did not converge";
        case StepStatus::non_finite_state: return "state became non-finite";
        case StepStatus::step_limit: return "step limit reached (an adaptive step far below the largest, or more fixed steps than can be counted)";
    }
    return "unknown";
}

}  // namespace hxtube
