#include "storage/run_file_tables.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include "analyses/analysis.hpp"
#include "h5.hpp"
#include "hxtube/observers/history.hpp"
#include "hxtube/tubes/node_history.hpp"
#include "metric_columns.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

h5::Handle open_run_file(const std::string& file) {
    if (!std::filesystem::is_regular_file(file) || H5Fis_hdf5(file.c_str()) <= 0)
        throw std::runtime_error(fmt::format("{} is not an HDF5 file", file));
    return h5::open_file_read(file);
}

// One group of a table: where it is and the key cells its rows get (support_index, node ...).
struct Part {
    std::string group;
    std::vector<double> keys;
};

// The groups a table's rows come from, and the names of its key columns.
struct Source {
    std::vector<Column> keys;
    std::vector<Part> parts;
};

// A group named by an index (a support's, a node's); anything else is a damaged or foreign file.
double index_of(const std::string& text, const std::string& where) {
    std::size_t used = 0;
    long long i = -1;
    try {
        i = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || i < 0)
        throw std::runtime_error(fmt::format("{}/{} is not named by an index: not a run file's", where, text));
    return static_cast<double>(i);
}

// The indexed groups under `parent`, by index.
std::vector<Part> indexed_parts(hid_t f, const std::string& parent) {
    h5::Handle all(H5Gopen2(f, parent.c_str(), H5P_DEFAULT), H5Gclose);
    if (!all) throw std::runtime_error(fmt::format("/{} is not a group", parent));
    std::vector<Part> parts;
    for (const std::string& id : h5::children(all.get())) parts.push_back({parent + "/" + id, {index_of(id, "/" + parent)}});
    std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.keys[0] < b.keys[0]; });
    return parts;
}

// Every support's group: /supports/<i> of a tube with supports at nodes, else the root.
std::vector<Part> support_parts(hid_t f) {
    if (!h5::exists(f, "supports")) return {{"/", {0}}};
    return indexed_parts(f, "supports");
}

Source source(hid_t f, const std::string& name) {
    if (name == "history" || name == "impacts" || name == "impact_forces" || name == "spectrum") {
        Source s{{support_index_column()}, {}};
        for (Part p : support_parts(f)) {
            p.group = (p.group == "/" ? "" : p.group + "/") + name;
            if (h5::exists(f, p.group)) s.parts.push_back(p);
        }
        return s;
    }
    if (name == "nodes" && h5::exists(f, "nodes"))
        return {{{"node", "int64", "1", "the node whose history the row is (0-based)"}}, indexed_parts(f, "nodes")};
    if (name == "modes" && h5::exists(f, "modes")) return {{}, {{"modes", {}}}};
    return {};
}

// The column order the writer declares; any other dataset after them, by name.
std::vector<std::string> declared_order(const std::string& name) {
    std::vector<std::string> order;
    if (name == "history")
        for (const HistoryColumn& c : History::columns) order.emplace_back(c.name);
    if (name == "nodes")
        for (const HistoryColumn& c : NodeHistory::columns) order.emplace_back(c.name);
    if (name == "impacts")
        for (const ColumnOf<ImpactRecord>& c : impact_record_columns()) order.push_back(c.column.name);
    if (name == "impact_forces")
        for (const ColumnOf<ImpactForceBin>& c : impact_force_columns()) order.push_back(c.column.name);
    if (name == "spectrum")
        for (const ColumnOf<SpectrumRow>& c : spectrum_columns()) order.push_back(c.column.name);
    if (name == "modes") order = {"frequency", "plane"};
    return order;
}

// The group's datasets as columns, appended below the rows already in `t`.
void append_group(hid_t f, const std::string& name, const Source& src, const Part& part, Table& t) {
    h5::Handle g(H5Gopen2(f, part.group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g) throw std::runtime_error(fmt::format("cannot open /{}", part.group));
    std::vector<std::string> names = h5::children(g.get()), order = declared_order(name);
    std::stable_sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
        const auto ia = std::find(order.begin(), order.end(), a) - order.begin();
        const auto ib = std::find(order.begin(), order.end(), b) - order.begin();
        return ia < ib;
    });
    std::vector<h5::ColumnData> data;
    for (const std::string& n : names) data.push_back(h5::read_column(g.get(), n));
    const std::size_t rows = data.empty() ? 0 : std::max(data[0].numbers.size(), data[0].strings.size());
    for (std::size_t i = 0; i < data.size(); ++i)
        if (std::max(data[i].numbers.size(), data[i].strings.size()) != rows)
            throw std::runtime_error(fmt::format("/{}/{} has another length than its table's columns", part.group, names[i]));
    if (t.columns.empty()) {
        for (const Column& k : src.keys) t.columns.push_back(k);
        for (std::size_t i = 0; i < data.size(); ++i) {
            std::size_t len = 1;
            for (const std::string& v : data[i].strings) len = std::max(len, v.size());
            t.columns.push_back({names[i], data[i].is_string ? fmt::format("string{}", len) : "float64", data[i].units,
                                 data[i].description});
        }
        t.numbers.resize(t.columns.size());
        t.strings.resize(t.columns.size());
    } else if (t.columns.size() != src.keys.size() + data.size()) {
        throw std::runtime_error(fmt::format("/{} has other columns than the table's first group", part.group));
    }
    for (std::size_t k = 0; k < src.keys.size(); ++k) t.numbers[k].insert(t.numbers[k].end(), rows, part.keys[k]);
    for (std::size_t i = 0; i < data.size(); ++i) {
        const std::size_t c = src.keys.size() + i;
        if (t.columns[c].name != names[i] || t.is_string(c) != data[i].is_string)
            throw std::runtime_error(fmt::format("/{} has other columns than the table's first group", part.group));
        if (data[i].is_string) t.strings[c].insert(t.strings[c].end(), data[i].strings.begin(), data[i].strings.end());
        else t.numbers[c].insert(t.numbers[c].end(), data[i].numbers.begin(), data[i].numbers.end());
    }
    t.rows += rows;
}

// One row per support: its index, node (-1 for a tube without support nodes) and the summary's
// metrics (the run summary's, which `hxtube run --json` prints).
Table supports_table(hid_t f) {
    const json summary = json::parse(h5::read_string_attribute(f, "summary_json"), nullptr, false);
    if (!summary.is_object()) throw std::runtime_error("the run file's summary_json is damaged");
    const json rows = summary.contains("supports") ? summary["supports"] : json::array({summary});
    const std::vector<Part> parts = support_parts(f);
    Table t;
    t.columns = {support_index_column(), {"node", "int64", "1", "node of the support (0-based; -1 for a tube without nodes)"}};
    for (const ColumnOf<ImpactMetrics>& c : impact_metric_columns()) t.columns.push_back(c.column);
    t.numbers.assign(t.columns.size(), {});
    t.strings.assign(t.columns.size(), {});
    for (std::size_t r = 0; r < rows.size(); ++r) {
        double node = -1;
        if (parts[0].group != "/" && r < parts.size()) {
            h5::Handle g(H5Gopen2(f, parts[r].group.c_str(), H5P_DEFAULT), H5Gclose);
            node = index_of(h5::read_attribute_text(g.get(), "node"), "/" + parts[r].group + " node");
        }
        t.numbers[0].push_back(static_cast<double>(r));
        t.numbers[1].push_back(node);
        for (std::size_t c = 2; c < t.columns.size(); ++c) {
            const json& v = rows[r].contains(t.columns[c].name) ? rows[r][t.columns[c].name] : json();
            t.numbers[c].push_back(v.is_number() ? v.get<double>() : NAN);
        }
    }
    t.rows = rows.size();
    return t;
}

}  // namespace

const std::vector<std::string>& run_file_table_names() {
    static const std::vector<std::string> n{"history", "impacts", "impact_forces", "spectrum", "supports", "nodes", "modes"};
    return n;
}

bool is_run_file(const std::string& file) {
    try {
        const h5::Handle f = open_run_file(file);
        return H5Aexists(f.get(), "summary_json") > 0 && !h5::exists(f.get(), "points");
    } catch (const std::runtime_error&) {
        return false;
    }
}

std::vector<std::string> run_file_tables(const std::string& file) {
    const h5::Handle f = open_run_file(file);
    std::vector<std::string> names;
    for (const std::string& n : run_file_table_names())
        if (n == "supports" || !source(f.get(), n).parts.empty()) names.push_back(n);
    return names;
}

Table read_run_table(const std::string& file, const std::string& name) {
    const h5::Handle f = open_run_file(file);
    if (name == "supports") return supports_table(f.get());
    const Source src = source(f.get(), name);
    if (src.parts.empty()) {
        std::string have;
        for (const std::string& n : run_file_tables(file)) have += (have.empty() ? "" : ", ") + n;
        throw std::runtime_error(fmt::format("{} is a run file with no table {}; its tables are: {}", file, name, have));
    }
    Table t;
    for (const Part& p : src.parts) append_group(f.get(), name, src, p, t);
    return t;
}

}  // namespace hxtube
