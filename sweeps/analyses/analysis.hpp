// The seam for per-point analyses (docs/ARCHITECTURE.md, "Add an analysis"): an Analysis reads
// its options from the sweep config, checks each point, runs a point into its /points columns
// and the rows of any extra tables it declares. The sweep config, runner, journal, results file
// and `query` know analyses only through this interface and the registry; a new analysis is one
// file that registers itself (HXTUBE_REGISTER_ANALYSIS).
#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "column.hpp"
#include "config_reader.hpp"
#include "hxtube/analyses/requirements.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "registry.hpp"

namespace hxtube {

struct SweepPoint {
    std::int64_t id = 0;
    std::int64_t tube_index = 0;
    std::vector<double> params;  // one per swept parameter column, as resolved for this point
    RunSpec spec;
};

// An extra table an analysis writes: one row per (point, item); its first column is point_id.
struct TableSpec {
    std::string name, description;
    std::vector<Column> columns;
};

// What one point produces: cells of /points by column name, rows of extra tables by table name
// (each row a JSON array in the table's column order, point_id first).
struct PointOutput {
    nlohmann::json row = nlohmann::json::object();
    std::map<std::string, std::vector<nlohmann::json>> tables;
    std::string failure;  // empty: ok; else the reason, prefixed by the analysis' name
};

// A group of /points columns, present when `when` holds (documented in the schema).
struct ColumnGroup {
    std::string name;  // listed in the file's `analyses` attribute
    std::string when;  // "" (always) or the option that adds it
    std::vector<Column> columns;
};

// The first column of every extra table.
inline Column point_id_column() { return {"point_id", "int64", "1", "row of /points"}; }

// Which support a row of an extra table is of (0 for a tube with one support).
inline Column support_index_column() { return {"support_index", "int64", "1", "index in the config's supports list"}; }

// A per-support table of finite-element tubes: one row per (point, support) with these keys.
inline std::vector<Column> support_key_columns() {
    return {support_index_column(), {"node", "int64", "1", "node of the support (0-based)"}};
}
// Whether a sweep has a finite-element tube (`tube_heads`: each tube's first point), and with
// it the per-support tables.
// Throws ConfigError at `path` unless point p meets r (hxtube/analyses/requirements.hpp).
void require(const SweepPoint& p, const std::string& path, const Requirements& r);

inline bool any_supports_at_nodes(const std::vector<SweepPoint>& tube_heads) {
    return std::any_of(tube_heads.begin(), tube_heads.end(), [](const SweepPoint& p) { return p.spec.tube->supports_at_nodes(); });
}

// A table of point_id, `leading` and the declared columns.
template <class R>
TableSpec table_spec(std::string name, std::string description, const std::vector<ColumnOf<R>>& decl,
                     std::vector<Column> leading = {}) {
    TableSpec t{std::move(name), std::move(description), {point_id_column()}};
    t.columns.insert(t.columns.end(), leading.begin(), leading.end());
    for (const ColumnOf<R>& d : decl) t.columns.push_back(d.column);
    return t;
}

// One row per item into table `name`: `leading` cells (point_id first), then the declared ones.
template <class R, class Items>
void append_rows(PointOutput& out, const std::string& name, const nlohmann::json& leading,
                 const std::vector<ColumnOf<R>>& decl, const Items& items) {
    auto& rows = out.tables[name];
    for (const auto& item : items) {
        nlohmann::json row = leading;
        for (const ColumnOf<R>& d : decl) row.push_back(d.read(item));
        rows.push_back(std::move(row));
    }
}

class Analysis {
public:
    virtual ~Analysis() = default;
    virtual std::string name() const = 0;
    // One line for the schema and --help.
    virtual std::string description() const = 0;
    // Every group this analysis can add (the schema lists all) and those it adds as configured.
    virtual std::vector<ColumnGroup> column_groups() const = 0;
    virtual std::vector<ColumnGroup> active_column_groups() const { return column_groups(); }
    // Every table it can write, and those it writes as configured; `tube_heads` is the first
    // point of each tube (SweepPlan: a point's structure is its tube's).
    virtual std::vector<TableSpec> table_specs() const { return {}; }
    virtual std::vector<TableSpec> active_table_specs(const std::vector<SweepPoint>& /*tube_heads*/) const {
        return table_specs();
    }
    // Throws ConfigError (at /analyses/NAME/...) if the point cannot run this analysis.
    virtual void validate(const SweepPoint&) const {}
    // The integration steps running the point will take at most (for an adaptive scheme, as
    // many as its largest step implies): checked against the sweep's cap before any work.
    virtual double planned_steps(const SweepPoint& p) const { return ::hxtube::planned_steps(p.spec.integration); }
    // Fills every active column of `out.row` (NaN where undefined) and its tables' rows; a
    // numerical failure goes into out.failure, not an exception.
    virtual void run(const SweepPoint& p, PointOutput& out) const = 0;
};

// Reads the analysis' options from its config object; `base` is the resolved base run config.
using AnalysisFactory = std::function<std::unique_ptr<Analysis>(ConfigNode& options, const nlohmann::json& base)>;

struct AnalysisInfo {
    std::string name;
    AnalysisFactory make;
    int order;  // run and column order: the built-ins' documented order, others after
};

// Every registered analysis, in order.
std::vector<AnalysisInfo> registered_analyses();
// A fully described instance of each with default options (the schema, query help).
std::vector<std::unique_ptr<Analysis>> default_analyses();

// In an analysis' own file: HXTUBE_REGISTER_ANALYSIS("name", order, factory);
#define HXTUBE_REGISTER_ANALYSIS(name, order, factory) \
    HXTUBE_REGISTER_ENTRY(::hxtube::AnalysisInfo, "analysis", name, factory, order)

}  // namespace hxtube
