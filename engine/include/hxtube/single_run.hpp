// One tube, one support, one time run: assembles system, stepper and observers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hxtube/excitation.hpp"
#include "hxtube/fe_tube.hpp"
#include "hxtube/history.hpp"
#include "hxtube/impact_metrics.hpp"
#include "hxtube/integrate.hpp"
#include "hxtube/node_history.hpp"
#include "hxtube/parameters.hpp"
#include "hxtube/tube_2dof.hpp"
#include "hxtube/tube_6dof.hpp"

namespace hxtube {

enum class Scheme {
    rk4_added_mass,  // RK4 with the fluid inertia solved exactly with the tube's acceleration
    rk4_lagged,      // the paper's eq. (20): RK4 with the previous step's acceleration
    dopri5_events    // adaptive Dormand-Prince 5(4), exact added mass, events (lumped tubes)
};

struct IntegrationParams {
    Scheme scheme = Scheme::rk4_added_mass;
    double dt_s = 1e-6;          // the step; the largest step of the adaptive scheme
    double duration_s = 0.03;
    double rtol = 1e-7;          // adaptive scheme: local error per step, relative
    double event_time_tol_s = 1e-9;
};

// The adaptive scheme's options for a run.
AdaptiveOptions adaptive_options(const IntegrationParams& p);

// Integrates a lumped tube (Tube2Dof, Tube6Dof) with the run's scheme.
template <class System, class Observer>
IntegrateResult integrate_run(const System& sys, const typename System::State& x0, const IntegrationParams& p,
                              Observer&& observe, AdaptiveCounters* counters = nullptr) {
    if (p.scheme == Scheme::dopri5_events)
        return integrate_adaptive(sys, x0, 0.0, p.duration_s, adaptive_options(p), observe, counters);
    return integrate_const(sys, Rk4<System>{}, x0, 0.0, p.duration_s, p.dt_s, observe);
}

struct RunSpec {
    Tube2DofParams tube;
    std::optional<Tube6DofParams> tube6;  // set: the 6-DOF tube of eq. (21) instead of `tube`
    std::optional<FeTubeSpec> fe;  // set: the finite-element tube with its own supports and forces
    SupportParams support;
    FluidParams fluid;
    FilmParams film;
    Eigen::Vector4d initial = Eigen::Vector4d::Zero();  // y, z (m), vy, vz (m/s)
    Excitation excitation;
    IntegrationParams integration;
    double metrics_window_start_s = 0;
    double reversal_min_eccentricity = 0.5;
    bool keep_history = true;
    std::int64_t history_every = 10;
    SupportSkips skips;  // on; off only to measure them (`hxtube bench skips`)
};

struct RunResult {
    IntegrateResult integration;
    ImpactMetrics metrics;            // the (first) support's
    std::optional<History> history;
    // Every support of a finite-element tube (the first is also in metrics and history).
    std::vector<ImpactMetrics> support_metrics;
    std::vector<History> support_histories;
    std::vector<NodeHistory> node_histories;  // the nodes FeTubeSpec::history_nodes asks for
    std::optional<Modes> modes;  // of a finite-element tube, as the run used them
    double wall_time_s = 0;
    bool ok() const { return integration.status == StepStatus::ok; }
};

// The paper's Case 1 (Section 5: a free orbit from e = 0.17 mm at 0.34 m/s, 20 ms), as
// configs/case1.json has it.
RunSpec paper_case1();

Support make_support(const RunSpec& spec);
Tube2Dof make_tube_2dof(const RunSpec& spec);
Tube6Dof make_tube_6dof(const RunSpec& spec);
InertiaScheme inertia_scheme(const RunSpec& spec);
WallRate wall_rate(const RunSpec& spec);

RunResult run_single(const RunSpec& spec);

}  // namespace hxtube
