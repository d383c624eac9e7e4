#include "hxtube/analyses/single_run.hpp"

#include <chrono>

#include "hxtube/core/invariant.hpp"
#include "hxtube/core/numerics.hpp"

namespace hxtube {

namespace {

ImpactMetricsOptions metrics_options(const RunSpec& spec, const SupportParams& s) {
    ImpactMetricsOptions mo;
    mo.window_start_s = spec.metrics_window_start_s;
    mo.roughness_entry_radius_m = s.clearance_m - s.hs() - s.hr();
    mo.reversal_min_eccentricity = spec.reversal_min_eccentricity;
    mo.reversal_velocity_band_m_per_s = s.friction.stick_velocity_m_per_s;
    mo.clearance_m = s.clearance_m;
    return mo;
}

}  // namespace

RunResult run_single(const RunSpec& spec) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<SupportSite> sites = spec.tube->supports(spec);
    const bool per_support = spec.tube->supports_at_nodes();
    std::vector<ImpactMetricsObserver> metrics;
    std::vector<History> histories;
    std::vector<ResponseSpectrumObserver> spectra;
    if (spec.spectrum) spectra.assign(sites.size(), ResponseSpectrumObserver(*spec.spectrum));
    for (const SupportSite& s : sites) {
        metrics.emplace_back(metrics_options(spec, s.params));
        if (spec.keep_history) histories.emplace_back(spec.history_every, planned_steps(spec.integration));
    }
    const std::unique_ptr<TubeSimulation> sim = spec.tube->simulate(spec);
    const TubeObserver observe = [&](const TubeSample& sm) {
        HXTUBE_INVARIANT(sm.supports.size() == metrics.size(), "a sample of every support the model lists");
        for (std::size_t k = 0; k < sm.supports.size(); ++k) {
            const SupportState& s = sm.supports[k];
            metrics[k].observe(sm.t, sm.dt, *s.ev);
            if (spec.keep_history) histories[k].record(sm.t, s.x, s.v, *s.ev);
            if (!spectra.empty() && sm.t >= spec.metrics_window_start_s) spectra[k].observe(sm.t, s.x, s.v);
        }
    };
    sim->observe_start(observe);
    RunResult out;
    out.integration = sim->advance_to(spec.integration.duration_s, observe);
    out.integration.evaluations += numerics::kStartEvaluations;
    if (!metrics.empty()) out.metrics = metrics.front().result();
    if (!histories.empty()) out.history = histories.front();
    if (per_support) {
        for (const ImpactMetricsObserver& m : metrics) out.support_metrics.push_back(m.result());
        out.support_histories = std::move(histories);
    }
    for (const ResponseSpectrumObserver& s : spectra) out.spectra.push_back(s.result());
    sim->add_outputs(out);
    out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace hxtube
