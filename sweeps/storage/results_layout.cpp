#include "storage/results_layout.hpp"

#include <fmt/format.h>

#include "provenance.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

const std::vector<Column>& leading_columns() {
    static const std::vector<Column> c{
        {"point_id", "int64", "1", "index in the sweep's enumeration (tubes outermost, then axes, first axis slowest)"},
        {"tube_index", "int64", "1", "index into the config's tubes list (0 without one)"}};
    return c;
}

const std::vector<Column>& trailing_columns() {
    static const std::vector<Column> c{
        {"status", "string8", "", "ok or failed"},
        {"failure", "string96", "", "why the point failed (empty when ok)"},
        {"wall_time_s", "float64", "s", "wall time of the point"}};
    return c;
}

json field_json(const Column& c) {
    return {{"name", c.name}, {"dtype", c.dtype}, {"unit", c.unit}, {"description", c.description}};
}

json fields_json(const std::vector<Column>& cols) {
    json a = json::array();
    for (const Column& c : cols) a.push_back(field_json(c));
    return a;
}

}  // namespace

std::vector<Column> point_columns(const SweepPlan& plan) {
    std::vector<Column> cols = leading_columns();
    for (const ParameterColumn& c : plan.params) cols.push_back({c.name, "float64", c.unit, "swept parameter " + c.path});
    for (const auto& a : plan.analyses)
        for (const ColumnGroup& g : a->active_column_groups()) cols.insert(cols.end(), g.columns.begin(), g.columns.end());
    for (const Column& c : trailing_columns()) cols.push_back(c);
    return cols;
}

void check_column_names(const SweepPlan& plan) {
    std::vector<Column> fixed = leading_columns();
    for (const Column& c : trailing_columns()) fixed.push_back(c);
    for (const auto& a : plan.analyses)
        for (const ColumnGroup& g : a->active_column_groups()) fixed.insert(fixed.end(), g.columns.begin(), g.columns.end());
    for (const ParameterColumn& p : plan.params)
        for (const Column& c : fixed)
            if (p.name == c.name)
                throw ConfigError::at("/axes", fmt::format("the swept parameter {} would be named \"{}\", "
                                                       "a column the table already has; give its axis a \"name\"", p.path, p.name));
}

std::vector<TableSpec> plan_tables(const SweepPlan& plan) {
    std::vector<TableSpec> t;
    for (const auto& a : plan.analyses)
        for (TableSpec& s : a->active_table_specs(plan.tube_heads)) t.push_back(std::move(s));
    return t;
}

const std::vector<RootAttribute>& root_attributes() {
    using P = SweepPlan;
    using S = SnapshotInfo;
    static const std::vector<RootAttribute> a = [] {
        std::vector<RootAttribute> a{
        {"schema_version", "int64", "version of this layout", [](const P&, const S&) { return json(kResultsSchemaVersion); }},
        {"hxtube_version", "string", "version of the hxtube that wrote the file",
         [](const P&, const S&) { return json(HXTUBE_VERSION); }},
        {"provenance", "string", "JSON: version, git commit, command line, UTC time, host and library versions of the run "
         "that wrote this snapshot", [](const P&, const S&) { return json(provenance().dump()); }},
        {"config_json", "string", "the sweep configuration as resolved (defaults filled in, the base inline): it runs again as is",
         [](const P& p, const S&) { return json(p.config.dump()); }},
        {"fingerprint", "string", "the sweep's fingerprint (its canonical resolved config and this layout's version)",
         [](const P& p, const S&) { return json(p.config_hash); }},
        {"parameter_columns", "string", "JSON list of {column, path, unit} for the swept parameters",
         [](const P& p, const S&) {
             json l = json::array();
             for (const ParameterColumn& c : p.params) l.push_back({{"column", c.name}, {"path", c.path}, {"unit", c.unit}});
             return json(l.dump());
         }},
        {"analyses", "string", "JSON list of the column groups of the analyses run per point",
         [](const P& p, const S&) { return json(json(p.analysis_names()).dump()); }},
        {"tube_names", "string", "JSON list of the tubes' names, indexed by tube_index",
         [](const P& p, const S&) { return json(json(p.tube_names).dump()); }},
        {"ranks", "int64", "MPI ranks of the run that wrote this snapshot",
         [](const P&, const S& s) { return json(static_cast<std::int64_t>(s.ranks)); }},
        {"threads_per_rank", "int64", "OpenMP threads per rank",
         [](const P&, const S& s) { return json(static_cast<std::int64_t>(s.threads_per_rank)); }},
        {"wall_time_s", "float64", "wall time of the run that wrote this snapshot (a resumed run counts from its own start)",
         [](const P&, const S& s) { return json(s.wall_time_s); }},
        {"points_total", "int64", "points in the sweep",
         [](const P& p, const S&) { return json(static_cast<std::int64_t>(p.points.size())); }},
        {"points_done", "int64", "points in this file", [](const P&, const S& s) { return json(s.points_done); }},
        {"points_failed", "int64", "points with status failed", [](const P&, const S& s) { return json(s.points_failed); }},
        {"slice_index", "int64", "this file's share of the points: those whose point_id % slice_count is slice_index",
         [](const P&, const S& s) { return json(s.slice_index); }},
        {"slice_count", "int64", "1 for the whole sweep; N for one of N slices (sweep --slice K/N; hxtube merge joins them)",
         [](const P&, const S& s) { return json(s.slice_count); }},
        {"complete", "int64", "1 once every point of the slice (the sweep, when slice_count is 1) is in the file",
         [](const P&, const S& s) { return json(static_cast<std::int64_t>(s.complete ? 1 : 0)); }},
        };
        for (const ProvenanceField& f : provenance_fields())
            a.push_back({f.key, "string", f.description, [key = f.key](const P&, const S&) { return provenance()[key]; }});
        return a;
    }();
    return a;
}

json results_schema() {
    json s;
    s["schema_version"] = kResultsSchemaVersion;
    s["description"] =
        "Layout of the HDF5 file written by `hxtube sweep`, generated from the analyses' column declarations "
        "(`hxtube schema`). Every table is a 1-D compound dataset (pandas.DataFrame(h5py.File(f)[name][()]) loads "
        "it); its attributes `units` and `descriptions` are lists of strings, one per field in field order. Strings "
        "are fixed-length ASCII. NaN marks a value not defined for a point (e.g. zeta when a half-power point lies "
        "outside the band, every column of an analysis that failed); an undefined integer is -1.";
    json attrs = json::array();
    for (const RootAttribute& a : root_attributes())
        attrs.push_back({{"name", a.name}, {"dtype", a.dtype}, {"description", a.description}});
    s["root_attributes"] = attrs;
    json points;
    points["description"] = kPointsDescription;
    points["leading_fields"] = fields_json(leading_columns());
    points["parameter_fields"] =
        "then one float64 field per swept parameter (axes and tube keys), named after the key's last path component "
        "(or the axis' name), with the unit the run config declares for the key";
    json groups = json::object(), tables = json::object();
    for (const auto& a : default_analyses()) {
        for (const ColumnGroup& g : a->column_groups())
            groups[g.name] = {{"analysis", a->name()}, {"when", g.when.empty() ? "always" : "option " + g.when + " is true"},
                              {"fields", fields_json(g.columns)}};
        for (const TableSpec& t : a->table_specs())
            tables[t.name] = {{"description", t.description}, {"written_by", a->name()}, {"fields", fields_json(t.columns)}};
    }
    points["analysis_fields"] = groups;
    points["trailing_fields"] = fields_json(trailing_columns());
    s["datasets"]["points"] = points;
    for (auto it = tables.begin(); it != tables.end(); ++it) s["datasets"][it.key()] = it.value();
    return s;
}

}  // namespace hxtube
