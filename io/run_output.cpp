#include "run_output.hpp"

#include <cmath>

#include "h5.hpp"

namespace hxtube {

nlohmann::json run_summary(const RunResult& r) {
    const ImpactMetrics& m = r.metrics;
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["status"] = r.ok() ? "ok" : "failed";
    if (!r.ok()) j["failure"] = describe(r.integration.status);
    j["t_end_s"] = r.integration.t_end;
    j["max_normal_force_N"] = m.max_normal_force_N;
    j["max_tangential_force_N"] = m.max_tangential_force_N;
    j["normal_force_at_roughness_entry_N"] = num(m.normal_force_at_roughness_entry_N);
    j["contact_count"] = m.contact_count;
    j["sliding_reversal_count"] = m.sliding_reversal_count;
    j["contact_time_fraction"] = m.contact_time_fraction;
    j["wear_work_rate_W"] = m.wear_work_rate_W;
    j["mean_impact_force_N"] = m.mean_impact_force_N;
    j["rms_impact_force_N"] = m.rms_impact_force_N;
    j["metrics_window_s"] = m.window_s;
    j["steps"] = r.integration.steps;
    j["wall_time_s"] = r.wall_time_s;
    return j;
}

void write_run_file(const std::string& path, const RunConfig& cfg, const RunResult& r) {
    h5::AtomicFile file(path);
    h5::write_attribute(file.id(), "hxtube_version", std::string(HXTUBE_VERSION));
    h5::write_attribute(file.id(), "config_json", cfg.resolved.dump());
    h5::write_attribute(file.id(), "summary_json", run_summary(r).dump());
    if (r.history) {
        h5::Handle g = h5::create_group(file.id(), "history");
        for (std::size_t i = 0; i < History::columns.size(); ++i)
            h5::write_column(g.get(), std::string(History::columns[i].name), r.history->column(i),
                             std::string(History::columns[i].unit));
    }
    h5::Handle g = h5::create_group(file.id(), "impacts");
    const auto& im = r.metrics.impacts;
    auto column = [&](auto field) {
        std::vector<double> v;
        v.reserve(im.size());
        for (const ImpactRecord& x : im) v.push_back(field(x));
        return v;
    };
    h5::write_column(g.get(), "start", column([](const ImpactRecord& x) { return x.start_s; }), "s");
    h5::write_column(g.get(), "duration", column([](const ImpactRecord& x) { return x.duration_s; }), "s");
    h5::write_column(g.get(), "peak_force", column([](const ImpactRecord& x) { return x.peak_force_N; }), "N");
    h5::write_column(g.get(), "impulse", column([](const ImpactRecord& x) { return x.impulse_N_s; }), "N s");
    h5::write_column(g.get(), "impact_velocity",
                     column([](const ImpactRecord& x) { return x.impact_velocity_m_per_s; }), "m/s");
    file.commit();
}

}  // namespace hxtube
