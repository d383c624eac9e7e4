// Timing of the kernel itself: ns per support-force evaluation and RK4 steps per second.
#pragma once

#include "hxtube/analyses/single_run.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

struct KernelTiming {
    double ns_per_force_evaluation = 0;   // Tube2Dof::evaluate, incl. the wall Newton
    double mean_newton_iterations = 0;
    double steps_per_second = 0;          // whole run, metrics observer only
    double ns_per_step = 0;
    std::int64_t steps = 0;
    int repeats = 0;
};

// Minimum over `repeats` timings of each measurement on `spec` (history off), on fixed RK4
// steps (fixed_rk4).
KernelTiming benchmark_kernel(RunSpec spec, int repeats);

// The run on rk4_added_mass: as given if it is on a fixed-step scheme already, else at that
// scheme's default step. The per-step costs are measured on fixed steps, whose count is known.
RunSpec fixed_rk4(RunSpec spec);

}  // namespace hxtube
