#include "point_runner.hpp"

#include <chrono>
#include <cmath>
#include <exception>

namespace hxtube {

namespace {
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// The metrics that get an error estimate, as their columns are named.
struct EstimatedMetric {
    const char* column;
    double ImpactMetrics::*value;
};
constexpr EstimatedMetric kEstimated[] = {
    {"max_normal_force_N", &ImpactMetrics::max_normal_force_N},
    {"max_tangential_force_N", &ImpactMetrics::max_tangential_force_N},
    {"wear_work_rate_W", &ImpactMetrics::wear_work_rate_W},
    {"contact_time_fraction", &ImpactMetrics::contact_time_fraction}};

// A second run at a tighter setting, and the difference scaled to the error of the first.
// The RK4 schemes at half the step: first order here (docs/PERFORMANCE.md), so the error of
// m(dt) is about 2 |m(dt) - m(dt/2)|. dopri5_events at a tenth of the tolerance, its error
// being about proportional to it: |m(rtol) - m(rtol/10)| / 0.9.
void error_estimate(const SweepPoint& p, const ImpactMetrics& coarse, PointResult& out) {
    RunSpec fine = p.spec;
    const bool adaptive = p.spec.integration.scheme == Scheme::dopri5_events;
    if (adaptive) fine.integration.rtol *= 0.1;
    else fine.integration.dt_s *= 0.5;
    const RunResult r = run_single(fine);
    const double factor = adaptive ? 1.0 / 0.9 : 2.0;
    for (const EstimatedMetric& e : kEstimated)
        out.row[std::string(e.column) + "_error"] =
            number(r.ok() ? factor * std::abs(coarse.*e.value - r.metrics.*e.value) : NAN);
}

void transient(const SweepPoint& p, bool estimate, PointResult& out, std::string& failure) {
    const RunResult r = run_single(p.spec);
    const ImpactMetrics& m = r.metrics;
    nlohmann::json& row = out.row;
    row["max_normal_force_N"] = number(m.max_normal_force_N);
    row["max_tangential_force_N"] = number(m.max_tangential_force_N);
    row["max_penetration_m"] = number(m.max_penetration_m);
    row["normal_force_at_roughness_entry_N"] = number(m.normal_force_at_roughness_entry_N);
    row["contact_count"] = m.contact_count;
    row["sliding_reversal_count"] = m.sliding_reversal_count;
    row["contact_time_fraction"] = number(m.contact_time_fraction);
    row["wear_work_rate_W"] = number(m.wear_work_rate_W);
    row["mean_impact_force_N"] = number(m.impacts.empty() ? NAN : m.mean_impact_force_N);
    row["rms_impact_force_N"] = number(m.impacts.empty() ? NAN : m.rms_impact_force_N);
    double duration = 0;
    for (const ImpactRecord& im : m.impacts) duration += im.duration_s;
    row["mean_impact_duration_s"] = number(m.impacts.empty() ? NAN : duration / static_cast<double>(m.impacts.size()));
    row["transient_steps"] = r.integration.steps;
    out.impacts = m.impacts;
    for (std::size_t i = 0; i < r.support_metrics.size(); ++i) {
        const ImpactMetrics& s = r.support_metrics[i];
        out.supports.push_back({{"point_id", p.id}, {"support_index", i}, {"node", p.spec.fe->supports[i].node},
                                {"max_normal_force_N", number(s.max_normal_force_N)},
                                {"max_tangential_force_N", number(s.max_tangential_force_N)},
                                {"contact_count", s.contact_count}, {"contact_time_fraction", number(s.contact_time_fraction)},
                                {"wear_work_rate_W", number(s.wear_work_rate_W)},
                                {"rms_impact_force_N", number(s.impacts.empty() ? NAN : s.rms_impact_force_N)}});
    }
    if (!r.ok()) failure = std::string("transient: ") + describe(r.integration.status);
    else if (estimate) error_estimate(p, m, out);
}

void frequency(const SweepPoint& p, const FrequencyResponseOptions& o, PointResult& out, std::string& failure) {
    const FrequencyResponse fr = frequency_response(p.spec, o);
    nlohmann::json& row = out.row;
    row["resonant_frequency_Hz"] = number(fr.resonant_frequency_Hz);
    row["peak_amplitude_m"] = number(fr.peak_amplitude_m);
    row["half_power_low_Hz"] = number(fr.half_power_low_Hz);
    row["half_power_high_Hz"] = number(fr.half_power_high_Hz);
    row["zeta"] = number(fr.zeta);
    row["zeta_status"] = fr.zeta_status;
    row["frequency_steps"] = fr.steps;
    out.curve = fr.curve;
    if (fr.status != StepStatus::ok) failure = std::string("frequency response: ") + describe(fr.status);
}
void ratio(const SweepPoint& p, const ModelRatioOptions& o, PointResult& out, std::string& failure) {
    const ModelRatio m = model_ratio(p.spec, o);
    out.row["model_ratio_mean"] = number(m.mean);
    out.row["model_ratio_force_weighted"] = number(m.force_weighted);
    out.row["model_ratio_samples"] = m.samples;
    out.row["model_ratio_steps"] = m.steps;
    out.ratio_history = m.history;
    if (m.status != StepStatus::ok) failure = std::string("model ratio: ") + describe(m.status);
}
}  // namespace

PointResult run_point(const SweepPlan& plan, const SweepPoint& p) {
    const auto start = std::chrono::steady_clock::now();
    PointResult out;
    out.id = p.id;
    out.row["point_id"] = p.id;
    out.row["tube_index"] = p.tube_index;
    for (std::size_t i = 0; i < plan.params.size(); ++i) out.row[plan.params[i].name] = number(p.params[i]);
    std::string failure;
    try {
        if (plan.analyses.transient) transient(p, plan.analyses.transient_error_estimate, out, failure);
        if (plan.analyses.frequency_response && failure.empty())
            frequency(p, *plan.analyses.frequency_response, out, failure);
        if (plan.analyses.model_ratio && failure.empty()) ratio(p, *plan.analyses.model_ratio, out, failure);
    } catch (const std::exception& e) {
        failure = std::string("exception: ") + e.what();
    }
    out.row["status"] = failure.empty() ? "ok" : "failed";
    out.row["failure"] = failure;
    out.row["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

nlohmann::json to_json(const PointResult& r) {
    nlohmann::json j{{"id", r.id}, {"row", r.row}};
    auto& c = j["curve"] = nlohmann::json::array();
    for (const FrequencyPoint& p : r.curve) c.push_back({p.frequency_Hz, p.amplitude_m, p.cycles, p.steady});
    auto& im = j["impacts"] = nlohmann::json::array();
    for (const ImpactRecord& x : r.impacts)
        im.push_back({x.start_s, x.duration_s, x.peak_force_N, x.impulse_N_s, x.impact_velocity_m_per_s});
    auto& h = j["ratio_history"] = nlohmann::json::array();
    for (const ModelRatioSample& x : r.ratio_history) h.push_back({x.t_s, x.short_N, x.finite_N, x.dt_s});
    j["supports"] = r.supports;
    return j;
}

PointResult point_result_from_json(const nlohmann::json& j) {
    PointResult r;
    r.id = j.at("id").get<std::int64_t>();
    r.row = j.at("row");
    for (const auto& c : j.at("curve"))
        r.curve.push_back({c[0].get<double>(), c[1].get<double>(), c[2].get<int>(), c[3].get<bool>()});
    for (const auto& x : j.at("impacts"))
        r.impacts.push_back({x[0].get<double>(), x[1].get<double>(), x[2].get<double>(), x[3].get<double>(), x[4].get<double>()});
    for (const auto& x : j.at("ratio_history"))
        r.ratio_history.push_back({x[0].get<double>(), x[1].get<double>(), x[2].get<double>(), x[3].get<double>()});
    r.supports = j.value("supports", nlohmann::json::array());
    return r;
}

}  // namespace hxtube
