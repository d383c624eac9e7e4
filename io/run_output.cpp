#include "run_output.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "h5.hpp"
#include "metric_columns.hpp"
#include "provenance.hpp"

namespace hxtube {

namespace {

nlohmann::json metrics_json(const ImpactMetrics& m) {
    nlohmann::json j = nlohmann::json::object();
    fill_row(j, impact_metric_columns(), m);
    return j;
}

// One dataset per column, the time `t` their dimension scale.
template <std::size_t N, class Data>
void write_history(hid_t group, const std::array<HistoryColumn, N>& columns, Data data) {
    for (std::size_t i = 0; i < N; ++i)
        h5::write_column(group, std::string(columns[i].name), data(i), std::string(columns[i].unit),
                         std::string(columns[i].description));
    h5::attach_scale(group, "t");
}

// Declared columns (io/metric_columns.cpp) of `items` as group `name` of `parent`, one dataset
// each; the group, for attributes of its own.
template <class R, class Items>
h5::Handle write_declared(hid_t parent, const std::string& name, const std::vector<ColumnOf<R>>& decl, const Items& items) {
    h5::Handle g = h5::create_group(parent, name);
    for (const ColumnOf<R>& c : decl) {
        std::vector<double> v;
        v.reserve(items.size());
        for (const R& x : items) {
            const nlohmann::json cell = c.read(x);
            v.push_back(cell.is_number() ? cell.get<double>() : NAN);
        }
        h5::write_column(g.get(), c.column.name, v, c.column.unit, c.column.description);
    }
    return g;
}

// A support's history, impacts, their peak forces' distribution and (if asked) its displacement
// PSD under `parent`.
void write_support(hid_t parent, const History* history, const ImpactMetrics& m, const ResponseSpectrum* spectrum,
                   int bins) {
    if (history) {
        h5::Handle g = h5::create_group(parent, "history");
        write_history(g.get(), History::columns, [&](std::size_t i) -> const auto& { return history->column(i); });
    }
    write_declared(parent, "impacts", impact_record_columns(), m.impacts);
    std::vector<double> peaks;
    for (const ImpactRecord& x : m.impacts) peaks.push_back(x.peak_force_N);
    write_declared(parent, "impact_forces", impact_force_columns(), impact_force_distribution(peaks, m.window_s, bins));
    if (spectrum) {
        const h5::Handle g = write_declared(parent, "spectrum", spectrum_columns(), spectrum_rows(*spectrum));
        h5::write_attribute(g.get(), "averages", spectrum->averages);
        h5::write_attribute(g.get(), "resolution_Hz", spectrum->resolution_Hz);
    }
}

}  // namespace

void check_history_size(const RunSpec& spec) {
    const double rows = planned_steps(spec.integration) / static_cast<double>(spec.history_every);
    if (spec.keep_history && rows > kMaxHistoryRows)
        throw ConfigError::at("/output/history_every",
                          fmt::format("the run would record {:.3g} history rows, "
                                      "more than {:.3g}; record every {:.0f} steps or more", rows, kMaxHistoryRows,
                                      std::ceil(planned_steps(spec.integration) / kMaxHistoryRows)));
}

nlohmann::json run_summary(const RunResult& r, const RunSpec& spec) {
    nlohmann::json j = metrics_json(r.metrics);
    j["status"] = r.ok() ? "ok" : "failed";
    if (!r.ok()) j["failure"] = describe(r.integration.status);
    j["t_end_s"] = r.integration.t_end;
    j["steps"] = r.integration.steps;
    j["step_rate"] = traits(spec.integration.scheme).adaptive ? nlohmann::json() : nlohmann::json(r.integration.max_step_rate);
    j["wall_time_s"] = r.wall_time_s;
    if (!r.support_metrics.empty()) {
        j["supports"] = nlohmann::json::array();
        for (const ImpactMetrics& m : r.support_metrics) j["supports"].push_back(metrics_json(m));
    }
    return j;
}

void write_run_file(const std::string& path, const RunConfig& cfg, const RunResult& r) {
    h5::AtomicFile file(path);
    h5::write_attribute(file.id(), "hxtube_version", std::string(HXTUBE_VERSION));
    const nlohmann::json origin = provenance();
    h5::write_attribute(file.id(), "provenance", origin.dump());
    for (const ProvenanceField& f : provenance_fields()) h5::write_attribute(file.id(), f.key, origin[f.key].get<std::string>());
    h5::write_attribute(file.id(), "config_json", cfg.resolved.dump());
    h5::write_attribute(file.id(), "summary_json", run_summary(r, cfg.spec).dump());
    const int bins = cfg.spec.impact_force_bins;
    auto spectrum = [&](std::size_t i) { return i < r.spectra.size() ? &r.spectra[i] : nullptr; };
    if (r.support_metrics.empty()) {
        write_support(file.id(), r.history ? &*r.history : nullptr, r.metrics, spectrum(0), bins);
    } else {
        // A tube with supports at its nodes: one group per support.
        const std::vector<SupportSite> sites = cfg.spec.tube->supports(cfg.spec);
        h5::Handle all = h5::create_group(file.id(), "supports");
        for (std::size_t i = 0; i < r.support_metrics.size(); ++i) {
            h5::Handle g = h5::create_group(all.get(), std::to_string(i));
            h5::write_attribute(g.get(), "node", static_cast<std::int64_t>(sites[i].node));
            write_support(g.get(), i < r.support_histories.size() ? &r.support_histories[i] : nullptr, r.support_metrics[i],
                          spectrum(i), bins);
        }
    }
    if (!r.node_histories.empty()) {
        h5::Handle all = h5::create_group(file.id(), "nodes");
        for (const NodeHistory& n : r.node_histories) {
            h5::Handle g = h5::create_group(all.get(), std::to_string(n.node()));
            write_history(g.get(), NodeHistory::columns, [&](std::size_t i) -> const auto& { return n.column(i); });
        }
    }
    if (r.modes) {
        h5::Handle g = h5::create_group(file.id(), "modes");
        const Modes& m = *r.modes;
        std::vector<double> f;
        std::vector<std::string> plane;
        for (int i = 0; i < m.omega_rad_per_s.size(); ++i) {
            f.push_back(m.omega_rad_per_s[i] / (2 * std::numbers::pi));
            plane.emplace_back(1, m.plane[static_cast<std::size_t>(i)]);
        }
        h5::write_column(g.get(), "frequency", f, "Hz", "natural frequency of the mode, ascending");
        h5::write_string_column(g.get(), "plane", plane,
                                "the mode's kind: y or z bending plane, x axial, t torsion (a straight tube); i in the "
                                "centreline's plane, o out of it (a curved one)");
    }
    file.commit();
}

}  // namespace hxtube
