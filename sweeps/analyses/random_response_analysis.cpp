// The `random_response` analysis: a tube under random forces run in batches until the targets'
// 95 % intervals are narrow enough, its statistics with their intervals, and Archard wear.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "analyses/analysis.hpp"
#include "hxtube/analyses/random_response.hpp"
#include "hxtube/core/numerics.hpp"
#include "hxtube/loads/random_load.hpp"
#include "hxtube/observers/impact_force_distribution.hpp"
#include "analyses/support_wear.hpp"
#include "metric_columns.hpp"
#include "spectrum_reader.hpp"

namespace hxtube {

namespace {

using nlohmann::json;
using RR = RandomResponse;

// One support's statistics with the wear life they give.
struct SupportResult {
    RandomStatistics stats;
    WearLife life, life_hi, life_lo;  // at the mean wear work rate and at the interval's ends
};

SupportResult with_wear(const RandomStatistics& stats, const ArchardWearParams& wear, const SupportParams& s) {
    const Estimate& e = stats.wear_work_rate_W;
    return {stats, support_wear(wear, e.mean, s), support_wear(wear, e.mean + e.ci95, s),
            support_wear(wear, std::max(0.0, e.mean - e.ci95), s)};
}

// A support's statistics and wear: the /points row (the first support's) and each row of
// /random_supports.
const std::vector<ColumnOf<SupportResult>>& support_columns() {
    using Result = SupportResult;
    static const std::vector<ColumnOf<Result>> c = [] {
        std::vector<ColumnOf<Result>> v;
        for (const RandomStatistic& s : random_statistics()) {
            const auto f = s.field;
            v.push_back(float_column<Result>(s.name, s.unit, s.description,
                                             [f](const Result& x) { return (x.stats.*f).mean; }));
            v.push_back(float_column<Result>(std::string(s.name) + "_ci95", s.unit,
                                             fmt::format("half-width of the 95 % confidence interval of {}", s.name),
                                             [f](const Result& x) { return (x.stats.*f).ci95; }));
        }
        for (ColumnOf<Result>& c : wear_life_columns_of<Result>([](const Result& x) { return x.life; }))
            v.push_back(std::move(c));
        v.push_back(float_column<Result>("wear_volume_rate_m3_per_s_ci95", "m3/s",
                                         "half-width of the 95 % confidence interval of wear_volume_rate_m3_per_s",
                                         [](const Result& x) {
                                             return 0.5 * (x.life_hi.volume_rate_m3_per_s - x.life_lo.volume_rate_m3_per_s);
                                         }));
        v.push_back(float_column<Result>("years_to_wall_loss_low", "year",
                                         "years_to_wall_loss at the upper end of the wear work rate's interval",
                                         [](const Result& x) { return x.life_hi.years_to_wall_loss; }));
        return v;
    }();
    return c;
}

const std::vector<ColumnOf<RR>>& run_columns() {
    using Result = RR;
    static const std::vector<ColumnOf<Result>> c = [] {
        std::vector<ColumnOf<Result>> v;
        v.push_back(float_column<Result>("simulated_s", "s", "simulated time, transient included",
                                         [](const Result& x) { return x.simulated_s; }));
        v.push_back(int_column<Result>("random_batches", "batches of batch_s averaged",
                                       [](const Result& x) { return x.batches; }));
        v.push_back(int_column<Result>("random_batch_merge",
                                       "consecutive batches merged per batch mean to pass the autocorrelation test",
                                       [](const Result& x) { return x.batch_merge; }));
        v.push_back(int_column<Result>("random_converged",
                                       "1 if every target reached target_rel_ci95 at every support before max_duration_s",
                                       [](const Result& x) { return x.converged ? 1 : 0; }));
        v.push_back(float_column<Result>("random_worst_rel_ci95", "1",
                                         "the largest target's 95 % half-width over its |mean| at the end",
                                         [](const Result& x) { return x.worst_rel_ci95; }));
        v.push_back(int_column<Result>("random_steps", "integration steps of the random response",
                                       [](const Result& x) { return x.steps; }));
        return v;
    }();
    return c;
}

const std::vector<Column>& spectrum_point_columns() {
    static const std::vector<Column> c{
        {"spectrum_averages", "int64", "1", "Welch segments averaged in /random_spectra (50 % overlap)"},
        {"spectrum_resolution_Hz", "float64", "Hz", "frequency resolution of /random_spectra, 1 / segment_s"}};
    return c;
}

struct Options {
    RandomResponseOptions run;
    ArchardWearParams wear;
    int impact_force_bins = 20;
};

Options read_options(ConfigNode& n) {
    Options o;
    RandomResponseOptions& r = o.run;
    r.target_rel_ci95 = n.number("target_rel_ci95", "1", r.target_rel_ci95, {0.0, 1.0, true, false});
    r.transient_s = n.number("transient_s", "s", r.transient_s, non_negative());
    r.batch_s = n.number("batch_s", "s", r.batch_s, positive());
    r.min_batches = static_cast<int>(n.integer("min_batches", r.min_batches, 4, 100000));
    r.max_duration_s = n.number("max_duration_s", "s", r.max_duration_s, positive());
    if (r.max_duration_s < r.transient_s + r.min_batches * r.batch_s)
        n.fail("max_duration_s", fmt::format("at least transient_s + min_batches x batch_s = {:g} s",
                                             r.transient_s + r.min_batches * r.batch_s));
    if (const json* t = n.raw("targets")) {
        const auto& names = random_statistic_names();
        const std::string expected = fmt::format("a non-empty list of statistics among: {}", fmt::join(names, ", "));
        if (!t->is_array() || t->empty()) n.fail("targets", expected);
        r.targets.clear();
        for (const json& x : *t) {
            if (!x.is_string() || std::find(names.begin(), names.end(), x.get<std::string>()) == names.end())
                n.fail("targets", expected);
            r.targets.push_back(x.get<std::string>());
        }
    }
    o.impact_force_bins = static_cast<int>(n.integer("impact_force_bins", o.impact_force_bins, 1, 100000));
    r.spectrum = read_spectrum(n, r.max_duration_s - r.transient_s, "the batches (max_duration_s - transient_s)");
    o.wear = read_wear(n);
    return o;
}

class RandomResponseAnalysis final : public Analysis {
public:
    explicit RandomResponseAnalysis(const Options& o) : o_(o) {}

    std::string name() const override { return "random_response"; }
    std::string description() const override {
        return "statistics of the response to random forces with 95 % intervals, run until they converge, and "
               "Archard wear";
    }
    std::vector<ColumnGroup> column_groups() const override {
        std::vector<Column> c = columns_of(support_columns());
        for (const Column& x : columns_of(run_columns())) c.push_back(x);
        return {{"random_response", "", c}, {"random_spectrum", "spectrum", spectrum_point_columns()}};
    }
    std::vector<ColumnGroup> active_column_groups() const override {
        std::vector<ColumnGroup> g = column_groups();
        if (!o_.run.spectrum) g.pop_back();
        return g;
    }
    std::vector<TableSpec> table_specs() const override {
        return {table_spec("random_impact_forces",
                           "the distribution of impact peak forces at every support over the batches (random_response "
                           "analysis): impact_force_bins equal bins from 0 to the largest peak, with the exceedance "
                           "curve; one row per (point, support, bin)",
                           impact_force_columns(), {support_index_column()}),
                table_spec("random_spectra",
                           "the displacement PSD at every support over the batches (random_response analysis with "
                           "\"spectrum\"): Welch, Hann window, 50 % overlap; one row per (point, support, frequency)",
                           spectrum_columns(), {support_index_column()}),
                table_spec("random_supports",
                           "every loose support of a finite-element tube (random_response analysis), one row per "
                           "(point, support); sort by wear_work_rate_W to rank them",
                           support_columns(), support_key_columns())};
    }
    std::vector<TableSpec> active_table_specs(const std::vector<SweepPoint>& tube_heads) const override {
        std::vector<TableSpec> t = table_specs();
        if (!any_supports_at_nodes(tube_heads)) t.pop_back();
        if (!o_.run.spectrum) t.erase(t.begin() + 1);
        return t;
    }

    void validate(const SweepPoint& p) const override {
        require(p, "/analyses/random_response", {.random_load = true, .a_support = true});
        if (!random_loads_realisable(p.spec.loads, o_.run.max_duration_s))
            throw ConfigError::at("/analyses/random_response/max_duration_s",
                              fmt::format("a random "
                                          "force over {:g} s needs more than {} samples",
                                          o_.run.max_duration_s, numerics::kMaxRandomSamples));
    }
    double planned_steps(const SweepPoint& p) const override {
        return std::ceil(o_.run.max_duration_s / p.spec.integration.dt_s);
    }

    void run(const SweepPoint& p, PointOutput& out) const override {
        // Its random forces are seeded for the point (SweepPoints).
        const RR r = random_response(p.spec, o_.run);
        const std::vector<SupportSite> sites = p.spec.tube->supports(p.spec);
        fill_row(out.row, support_columns(), with_wear(r.stats, o_.wear, sites.front().params));
        fill_row(out.row, run_columns(), r);
        if (p.spec.tube->supports_at_nodes())
            for (std::size_t k = 0; k < r.supports.size(); ++k) {
                const SupportResult x = with_wear(r.supports[k], o_.wear, sites[k].params);
                append_rows(out, "random_supports", json::array({p.id, static_cast<std::int64_t>(k), sites[k].node}),
                            support_columns(), std::span<const SupportResult>(&x, 1));
            }
        for (std::size_t k = 0; k < r.impact_peaks_N.size(); ++k)
            append_rows(out, "random_impact_forces", json::array({p.id, static_cast<std::int64_t>(k)}), impact_force_columns(),
                        impact_force_distribution(r.impact_peaks_N[k], r.batches_s, o_.impact_force_bins));
        if (o_.run.spectrum) {
            out.row["spectrum_averages"] = r.spectra.empty() ? 0 : r.spectra.front().averages;
            out.row["spectrum_resolution_Hz"] = r.spectra.empty() ? cell(NAN) : cell(r.spectra.front().resolution_Hz);
            for (std::size_t k = 0; k < r.spectra.size(); ++k)
                append_rows(out, "random_spectra", json::array({p.id, static_cast<std::int64_t>(k)}), spectrum_columns(),
                            spectrum_rows(r.spectra[k]));
        }
        if (r.status != StepStatus::ok) out.failure = std::string("random response: ") + describe(r.status);
    }

private:
    Options o_;
};

}  // namespace

HXTUBE_REGISTER_ANALYSIS("random_response", 3, [](ConfigNode& n, const json&) -> std::unique_ptr<Analysis> {
    return std::make_unique<RandomResponseAnalysis>(read_options(n));
});

}  // namespace hxtube
