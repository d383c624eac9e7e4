// The `model_ratio` analysis: short-length (eq. 1) against finite-length (eq. 23) normal film
// force on one diametral motion, the data behind F_mod (Fig. 9 and 10; `hxtube fit-fmod`).
#include <fmt/format.h>

#include "analyses/analysis.hpp"
#include "hxtube/analyses/model_ratio.hpp"

namespace hxtube {

namespace {

using nlohmann::json;
using MR = ModelRatio;
using MS = ModelRatioSample;

const std::vector<ColumnOf<MR>>& model_ratio_columns() {
    static const std::vector<ColumnOf<MR>> c{
        float_column<MR>("model_ratio_mean", "1",
                         "time mean of short (eq. 1) / finite (eq. 23) normal film force on one diametral motion, where "
                         "|finite| >= threshold x its peak",
                         [](const MR& m) { return m.mean; }),
        float_column<MR>("model_ratio_force_weighted", "1", "sum |short| / sum |finite| over the same samples",
                         [](const MR& m) { return m.force_weighted; }),
        int_column<MR>("model_ratio_samples", "samples in the mean", [](const MR& m) { return m.samples; }),
        int_column<MR>("model_ratio_steps", "integration steps", [](const MR& m) { return m.steps; }),
    };
    return c;
}

const std::vector<ColumnOf<MS>>& history_columns() {
    static const std::vector<ColumnOf<MS>> c{
        float_column<MS>("t_s", "s", "time", [](const MS& s) { return s.t_s; }),
        float_column<MS>("short_N", "N", "short-length normal film force, eq. (1)", [](const MS& s) { return s.short_N; }),
        float_column<MS>("finite_N", "N", "finite-length normal film force, eq. (23)", [](const MS& s) { return s.finite_N; }),
    };
    return c;
}

class ModelRatioAnalysis final : public Analysis {
public:
    explicit ModelRatioAnalysis(const ModelRatioOptions& o) : o_(o) {}

    std::string name() const override { return "model_ratio"; }
    std::string description() const override {
        return "short- against finite-length film force on one diametral motion (F_mod, eq. 24)";
    }
    std::vector<ColumnGroup> column_groups() const override { return {{"model_ratio", "", columns_of(model_ratio_columns())}}; }
    std::vector<TableSpec> table_specs() const override {
        return {table_spec("model_ratio_history",
                           "both film forces along the motion, decimated by history_every, present when the "
                           "model_ratio analysis asks for it",
                           history_columns())};
    }
    std::vector<TableSpec> active_table_specs(const std::vector<SweepPoint>&) const override {
        return o_.history_every > 0 ? table_specs() : std::vector<TableSpec>{};
    }

    void validate(const SweepPoint& p) const override {
        require(p, "/analyses/model_ratio", {.two_dof = true});
        if (!is_diametral(p.spec))
            throw ConfigError::at("/analyses/model_ratio",
                              fmt::format("point {} is not a diametral motion "
                                          "(eq. 23 is 1-D: y_m = vy_m_per_s = 0 and no force in y)", p.id));
    }

    void run(const SweepPoint& p, PointOutput& out) const override {
        const MR m = model_ratio(p.spec, o_);
        fill_row(out.row, model_ratio_columns(), m);
        append_rows(out, "model_ratio_history", json::array({p.id}), history_columns(), m.history);
        if (m.status != StepStatus::ok) out.failure = std::string("model ratio: ") + describe(m.status);
    }

private:
    ModelRatioOptions o_;
};

}  // namespace

HXTUBE_REGISTER_ANALYSIS("model_ratio", 2, [](ConfigNode& n, const json&) -> std::unique_ptr<Analysis> {
    ModelRatioOptions o;
    o.window_start_s = n.number("window_start_s", "s", o.window_start_s, non_negative());
    o.threshold_fraction = n.number("threshold_fraction", "1", o.threshold_fraction, {0.0, 1.0, false, true});
    o.history_every = n.integer("history_every", 0, 0, 1'000'000'000);
    return std::make_unique<ModelRatioAnalysis>(o);
});

}  // namespace hxtube
