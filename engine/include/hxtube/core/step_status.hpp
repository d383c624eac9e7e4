// Why a run stopped: ok, or the numerical failure a sweep point records with its reason.
#pragma once

namespace hxtube {

enum class StepStatus { ok, wall_newton_failed, wall_left_behind, unstable_step, non_finite_state, step_limit,
                        fluidelastic_runaway, interrupted };

const char* describe(StepStatus s);

}  // namespace hxtube
