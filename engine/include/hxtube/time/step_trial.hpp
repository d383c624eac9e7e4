// The stepper concept shared by every integration scheme (docs/ARCHITECTURE.md, "Add an
// integrator"). A Stepper<System> declares
//   static constexpr int order;              // global order on a smooth problem (tested)
//   static constexpr bool has_error_estimate;
//   StepTrial<System> attempt(sys, t, x, ev, mem, h) const;
// where `ev` is the evaluation at (t, x) and `mem` the support memory accepted there. An attempt
// commits nothing: the time loop (FixedStepIntegrator, AdaptiveIntegrator) decides whether to
// accept it. Steppers hold no state, so one object serves any number of trajectories.
#pragma once

#include <cstdint>

#include "hxtube/core/step_status.hpp"

namespace hxtube {

// The first failure among the stages' evaluations, in stage order (ok if none failed).
template <class... Evaluation>
StepStatus first_failure(const Evaluation&... ev) {
    StepStatus s = StepStatus::ok;
    ((s = s == StepStatus::ok ? ev.status() : s), ...);
    return s;
}

template <class System>
struct StepTrial {
    StepStatus status = StepStatus::ok;
    typename System::State x;       // the state at t + h
    typename System::Evaluation ev;  // the evaluation there (the next step's first stage)
    // The embedded local error estimate, componentwise (zero without an estimate).
    typename System::State err;
    int evaluations = 0;             // force evaluations this attempt made
    // The step times the stiffest rate its stages saw (fixed-step schemes; 0 when unknown):
    // beyond the scheme's stability limit a failure is the step's, not the physics'.
    double h_rate = 0;
    // A switch inside the step that System::mode does not show, in what the stepper itself
    // integrates (ArkImex: a wall's suction cap, in any stage). Steppers that do not look: false.
    bool stage_switch = false;
    bool ok() const { return status == StepStatus::ok; }
};

}  // namespace hxtube
