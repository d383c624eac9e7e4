// The `transient` analysis: one time run per point, the support's wear-relevant metrics, every
// impact, and for a finite-element tube every loose support; optionally an error estimate from
// a second run at a tighter setting of the integrator.
#include <fmt/format.h>
#include <span>

#include "analyses/analysis.hpp"
#include "analyses/support_wear.hpp"
#include "hxtube/core/numerics.hpp"
#include "metric_columns.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

// How each scheme's error estimate tightens its second run (SchemeTraits::refine_dt, refine_rtol).
std::string refinements() {
    std::string out;
    for (const SchemeTraits& t : schemes()) {
        std::string by;
        if (t.refine_dt != 1) by = fmt::format("dt_s x {:g}", t.refine_dt);
        if (t.refine_rtol != 1) by += fmt::format("{}rtol x {:g}", by.empty() ? "" : " and ", t.refine_rtol);
        out += fmt::format("{}{}: {}", out.empty() ? "" : "; ", t.name, by);
    }
    return out;
}

// A support's metrics and the wear life they give: a /supports row, the /points columns.
struct SupportRow {
    const ImpactMetrics* m;
    WearLife life;
};

const std::vector<ColumnOf<SupportRow>>& support_row_columns() {
    static const std::vector<ColumnOf<SupportRow>> c = [] {
        std::vector<ColumnOf<SupportRow>> v;
        for (const ColumnOf<ImpactMetrics>& m : impact_metric_columns())
            v.push_back({m.column, [read = m.read](const SupportRow& r) { return read(*r.m); }});
        for (ColumnOf<SupportRow>& w : wear_life_columns_of<SupportRow>([](const SupportRow& r) { return r.life; }))
            v.push_back(std::move(w));
        return v;
    }();
    return c;
}

// The metrics that get an error estimate.
const char* const kEstimated[] = {"max_normal_force_N", "max_tangential_force_N", "wear_work_rate_W",
                                  "contact_time_fraction"};

class Transient final : public Analysis {
public:
    Transient(bool estimate, const ArchardWearParams& wear) : estimate_(estimate), wear_(wear) {}

    std::string name() const override { return "transient"; }
    std::string description() const override {
        return "one time run per point: peak forces, impacts, wear work rate and Archard wear life (every support of "
               "an fe tube)";
    }

    std::vector<ColumnGroup> column_groups() const override {
        ColumnGroup main{"transient", "", columns_of(support_row_columns())};
        main.columns.push_back({"transient_steps", "int64", "1", "integration steps of the transient run"});
        main.columns.push_back({"transient_step_rate", "float64", "1",
                                "the fixed step times the stiffest rate its RK4 stages saw, the largest that three "
                                "steps in a row reached (0 for an adaptive scheme, whose error control sets its "
                                "steps): above RK4's stability limit 2.785 errors grew, and the result is suspect"});
        ColumnGroup err{"transient_error_estimate", "error_estimate", {}};
        for (const char* name : kEstimated) {
            const Column& c = impact_metric_column(name).column;
            err.columns.push_back({c.name + "_error", "float64", c.unit,
                                   fmt::format("estimated error of {}: the change in a second run with the integrator "
                                               "tightened ({}), scaled by the scheme's order; NaN if that run failed",
                                               c.name, refinements())});
        }
        return {main, err};
    }
    std::vector<ColumnGroup> active_column_groups() const override {
        std::vector<ColumnGroup> g = column_groups();
        if (!estimate_) g.pop_back();
        return g;
    }

    std::vector<TableSpec> table_specs() const override {
        return {table_spec("impacts",
                           "every impact of the transient analysis at every support, one row per (point, support, "
                           "impact), in time order per support",
                           impact_record_columns(), {support_index_column()}),
                table_spec("supports",
                           "every loose support of a finite-element tube (transient analysis), one row per (point, "
                           "support); sort by wear_work_rate_W to rank them",
                           support_row_columns(), support_key_columns())};
    }
    std::vector<TableSpec> active_table_specs(const std::vector<SweepPoint>& tube_heads) const override {
        std::vector<TableSpec> t = table_specs();
        if (!any_supports_at_nodes(tube_heads)) t.pop_back();
        return t;
    }
    void validate(const SweepPoint& p) const override {
        if (estimate_ && refined(p.spec.integration).rtol < numerics::kMinRtol)
            throw ConfigError::at("/analyses/transient/error_estimate",
                              fmt::format("point {} has rtol {:g}, "
                                          "and the estimate's second run at rtol/10 would be below the tightest "
                                          "tolerance, {:g}", p.id, p.spec.integration.rtol, numerics::kMinRtol));
    }
    double planned_steps(const SweepPoint& p) const override {
        const double run = ::hxtube::planned_steps(p.spec.integration);
        return estimate_ ? run + ::hxtube::planned_steps(refined(p.spec.integration)) : run;
    }

    void run(const SweepPoint& p, PointOutput& out) const override {
        const RunResult r = run_single(p.spec);
        const std::vector<SupportSite> sites = p.spec.tube->supports(p.spec);
        auto row_of = [&](const ImpactMetrics& m, std::size_t i) {
            return SupportRow{&m, support_wear(wear_, m.wear_work_rate_W, sites[i].params)};
        };
        fill_row(out.row, support_row_columns(), row_of(r.metrics, 0));
        out.row["transient_steps"] = r.integration.steps;
        out.row["transient_step_rate"] = r.integration.max_step_rate;
        const std::span<const ImpactMetrics> each =
            r.support_metrics.empty() ? std::span<const ImpactMetrics>(&r.metrics, 1) : std::span(r.support_metrics);
        for (std::size_t i = 0; i < each.size(); ++i)
            append_rows(out, "impacts", json::array({p.id, static_cast<std::int64_t>(i)}), impact_record_columns(),
                        each[i].impacts);
        for (std::size_t i = 0; i < r.support_metrics.size(); ++i)
            append_rows(out, "supports", json::array({p.id, static_cast<std::int64_t>(i), sites[i].node}),
                        support_row_columns(), std::vector<SupportRow>{row_of(each[i], i)});
        if (!r.ok()) out.failure = std::string("transient: ") + describe(r.integration.status);
        else if (estimate_) error_estimate(p, r.metrics, out);
    }

private:
    // A second run at the scheme's tighter setting, and the difference scaled to the error of
    // the first (SchemeTraits).
    void error_estimate(const SweepPoint& p, const ImpactMetrics& coarse, PointOutput& out) const {
        RunSpec fine = p.spec;
        fine.integration = refined(p.spec.integration);
        const RunResult r = run_single(fine);
        for (const char* name : kEstimated) {
            const auto& read = impact_metric_column(name).read;
            const double a = read(coarse).is_number() ? read(coarse).get<double>() : NAN;
            const double b = read(r.metrics).is_number() ? read(r.metrics).get<double>() : NAN;
            out.row[std::string(name) + "_error"] = cell(r.ok() ? estimated_error(p.spec.integration.scheme, a, b) : NAN);
        }
    }

    bool estimate_;
    ArchardWearParams wear_;
};

}  // namespace

HXTUBE_REGISTER_ANALYSIS("transient", 0, [](ConfigNode& n, const nlohmann::json&) -> std::unique_ptr<Analysis> {
    const bool estimate = n.boolean("error_estimate", false);
    return std::make_unique<Transient>(estimate, read_wear(n));
});

}  // namespace hxtube
