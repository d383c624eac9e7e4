#include "hxtube/single_run.hpp"

#include <chrono>

namespace hxtube {

Tube2Dof make_tube_2dof(const RunSpec& spec) {
    const InertiaScheme inertia = spec.integration.scheme == Scheme::rk4_lagged
                                      ? InertiaScheme::lagged
                                      : InertiaScheme::exact_added_mass;
    return Tube2Dof(spec.tube, Support(spec.support, spec.fluid, spec.film, inertia), spec.excitation);
}

RunResult run_single(const RunSpec& spec) {
    const auto start = std::chrono::steady_clock::now();
    const Tube2Dof sys = make_tube_2dof(spec);
    const SupportParams& s = spec.support;
    ImpactMetricsOptions mo;
    mo.window_start_s = spec.metrics_window_start_s;
    mo.roughness_entry_radius_m = s.clearance_m - s.hs() - s.hr();
    mo.reversal_min_eccentricity = spec.reversal_min_eccentricity;
    mo.reversal_velocity_band_m_per_s = s.friction.stick_velocity_m_per_s;
    mo.clearance_m = s.clearance_m;
    ImpactMetricsObserver metrics(mo);

    RunResult out;
    const auto steps = static_cast<std::int64_t>(spec.integration.duration_s / spec.integration.dt_s);
    if (spec.keep_history) out.history.emplace(spec.history_every, steps + 1);
    auto observe = [&](const auto& sample) {
        metrics(sample);
        if (out.history) (*out.history)(sample);
    };
    out.integration = integrate_const(sys, Rk4<Tube2Dof>{}, spec.initial, 0.0,
                                      spec.integration.duration_s, spec.integration.dt_s, observe);
    out.metrics = metrics.result();
    out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace hxtube
