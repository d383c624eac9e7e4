// Short-length against finite-length film along one 1-D (diametral) motion: the data behind
// F_mod, eq. (24), and the paper's Fig. 9 and 10.
//
// Both forces are evaluated on the same motion (the tube driven by the configured film), at the
// same effective kinematics (e - Xw, v_n - Xw', a_n), each without F_mod. Two separate motions,
// one per model, drift out of phase within a few cycles and their force ratio stops meaning
// anything (EQUATIONS.md, notes on Fig. 10).
#pragma once

#include <cstdint>
#include <vector>

#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

struct ModelRatioOptions {
    double window_start_s = 0;
    // Samples where |F_finite| is below this fraction of its peak are left out of the mean, so
    // near-zero forces (at rest points and reversals) cannot dominate a ratio of small numbers.
    double threshold_fraction = 0.1;
    std::int64_t history_every = 0;  // keep every n-th sample of both forces (0: none)
};

struct ModelRatioSample {
    double t_s, short_N, finite_N;
    double dt_s;  // the step that led to it (its weight in the time means)
};

struct ModelRatio {
    double mean = NAN;            // time mean of short/finite over the retained samples
    double force_weighted = NAN;  // time integral of |short| over that of |finite|, same samples
    std::int64_t samples = 0;     // retained samples
    std::vector<ModelRatioSample> history;
    StepStatus status = StepStatus::ok;
    std::int64_t steps = 0;
};

// The motion must be diametral (along z, y = vy = 0, no y force): eq. (23) is a 1-D model.
bool is_diametral(const RunSpec& spec);

ModelRatio model_ratio(const RunSpec& spec, const ModelRatioOptions& o);

}  // namespace hxtube
