#include "results_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>

#include "embedded.hpp"
#include "h5.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

std::vector<Column> columns_of(const json& fields) {
    std::vector<Column> out;
    for (const json& f : fields)
        out.push_back({f.at("name"), f.at("dtype"), f.value("unit", ""), f.value("description", "")});
    return out;
}

std::size_t string_size(const std::string& dtype) { return std::stoul(dtype.substr(6)); }

std::size_t field_size(const Column& c) {
    return c.dtype == "float64" || c.dtype == "int64" ? 8 : string_size(c.dtype);
}

// A compound dataset from JSON rows; missing or null numbers are NaN (or 0 for integers).
void write_table(hid_t parent, const std::string& name, const std::vector<Column>& cols,
                 const std::vector<const json*>& rows, const std::string& description) {
    std::size_t size = 0;
    std::vector<std::size_t> offset;
    for (const Column& c : cols) { offset.push_back(size); size += field_size(c); }
    h5::Handle type(H5Tcreate(H5T_COMPOUND, size), H5Tclose);
    std::vector<h5::Handle> strings;
    for (std::size_t i = 0; i < cols.size(); ++i) {
        hid_t t = cols[i].dtype == "float64" ? H5T_IEEE_F64LE : H5T_STD_I64LE;
        if (cols[i].dtype.rfind("string", 0) == 0) {
            strings.emplace_back(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(strings.back().get(), string_size(cols[i].dtype));
            H5Tset_strpad(strings.back().get(), H5T_STR_NULLPAD);
            t = strings.back().get();
        }
        H5Tinsert(type.get(), cols[i].name.c_str(), offset[i], t);
    }
    std::vector<unsigned char> buf(size * rows.size(), 0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        unsigned char* rec = buf.data() + r * size;
        for (std::size_t i = 0; i < cols.size(); ++i) {
            const json* v = rows[r]->contains(cols[i].name) ? &rows[r]->at(cols[i].name) : nullptr;
            if (cols[i].dtype == "float64") {
                const double x = v && v->is_number() ? v->get<double>() : NAN;
                std::memcpy(rec + offset[i], &x, 8);
            } else if (cols[i].dtype == "int64") {
                const std::int64_t x = v && v->is_number() ? v->get<std::int64_t>() : 0;
                std::memcpy(rec + offset[i], &x, 8);
            } else {
                const std::string s = v && v->is_string() ? v->get<std::string>() : "";
                std::memcpy(rec + offset[i], s.data(), std::min(s.size(), field_size(cols[i])));
            }
        }
    }
    const hsize_t n = rows.size();
    h5::Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    h5::Handle ds(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!ds) throw std::runtime_error("HDF5: cannot create " + name);
    if (n > 0 && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        throw std::runtime_error("HDF5: cannot write " + name);
    json units = json::object(), descriptions = json::object();
    for (const Column& c : cols) { units[c.name] = c.unit; descriptions[c.name] = c.description; }
    h5::write_attribute(ds.get(), "units", units.dump());
    h5::write_attribute(ds.get(), "descriptions", descriptions.dump());
    h5::write_attribute(ds.get(), "description", description);
}

}  // namespace

const json& results_schema() {
    static const json schema = json::parse(embedded::results_schema);
    return schema;
}

std::vector<Column> point_columns(const SweepPlan& plan) {
    const json& p = results_schema()["datasets"]["points"];
    std::vector<Column> cols = columns_of(p["leading_fields"]);
    for (const ParameterColumn& c : plan.params)
        cols.push_back({c.name, "float64", c.unit, "swept parameter " + c.path});
    for (const std::string& a : plan.analyses.names())
        for (const Column& c : columns_of(p["analysis_fields"][a])) cols.push_back(c);
    for (const Column& c : columns_of(p["trailing_fields"])) cols.push_back(c);
    return cols;
}

void write_results_snapshot(const std::string& path, const SweepPlan& plan,
                            const std::map<std::int64_t, PointResult>& done, const SnapshotInfo& info) {
    const json& schema = results_schema();
    h5::AtomicFile file(path);
    const hid_t root = file.id();
    std::int64_t failed = 0;
    std::vector<const json*> rows;
    std::vector<json> curve_rows, impact_rows, ratio_rows;
    std::vector<const json*> support_rows;
    for (const auto& [id, r] : done) {
        rows.push_back(&r.row);
        failed += r.row.value("status", "") != "ok";
        for (const FrequencyPoint& p : r.curve)
            curve_rows.push_back({{"point_id", id}, {"frequency_Hz", p.frequency_Hz}, {"amplitude_m", p.amplitude_m},
                                  {"cycles", p.cycles}, {"steady", p.steady ? 1 : 0}});
        for (const ImpactRecord& x : r.impacts)
            impact_rows.push_back({{"point_id", id}, {"start_s", x.start_s}, {"duration_s", x.duration_s},
                                   {"peak_force_N", x.peak_force_N}, {"impulse_N_s", x.impulse_N_s},
                                   {"impact_velocity_m_per_s", x.impact_velocity_m_per_s}});
        for (const json& s : r.supports) support_rows.push_back(&s);
        for (const ModelRatioSample& x : r.ratio_history)
            ratio_rows.push_back({{"point_id", id}, {"t_s", x.t_s}, {"short_N", x.short_N}, {"finite_N", x.finite_N}});
    }
    h5::write_attribute(root, "schema_version", schema["schema_version"].get<std::int64_t>());
    h5::write_attribute(root, "hxtube_version", std::string(HXTUBE_VERSION));
    h5::write_attribute(root, "config_json", plan.config.dump());
    json params = json::array();
    for (const ParameterColumn& c : plan.params) params.push_back({{"column", c.name}, {"path", c.path}});
    h5::write_attribute(root, "parameter_columns", params.dump());
    h5::write_attribute(root, "analyses", json(plan.analyses.names()).dump());
    h5::write_attribute(root, "tube_names", json(plan.tube_names).dump());
    h5::write_attribute(root, "ranks", static_cast<std::int64_t>(info.ranks));
    h5::write_attribute(root, "threads_per_rank", static_cast<std::int64_t>(info.threads_per_rank));
    h5::write_attribute(root, "wall_time_s", info.wall_time_s);
    h5::write_attribute(root, "points_total", static_cast<std::int64_t>(plan.points.size()));
    h5::write_attribute(root, "points_done", static_cast<std::int64_t>(done.size()));
    h5::write_attribute(root, "points_failed", failed);
    h5::write_attribute(root, "complete", static_cast<std::int64_t>(info.complete ? 1 : 0));

    const json& ds = schema["datasets"];
    write_table(root, "points", point_columns(plan), rows, ds["points"]["description"]);
    auto pointers = [](const std::vector<json>& v) {
        std::vector<const json*> p;
        for (const json& x : v) p.push_back(&x);
        return p;
    };
    if (plan.analyses.frequency_response)
        write_table(root, "frequency_response", columns_of(ds["frequency_response"]["fields"]), pointers(curve_rows),
                    ds["frequency_response"]["description"]);
    if (plan.analyses.transient)
        write_table(root, "impacts", columns_of(ds["impacts"]["fields"]), pointers(impact_rows), ds["impacts"]["description"]);
    const bool any_fe = std::any_of(plan.points.begin(), plan.points.end(), [](const SweepPoint& p) { return p.spec.fe.has_value(); });
    if (plan.analyses.transient && any_fe)
        write_table(root, "supports", columns_of(ds["supports"]["fields"]), support_rows, ds["supports"]["description"]);
    if (plan.analyses.model_ratio && plan.analyses.model_ratio->history_every > 0)
        write_table(root, "model_ratio_history", columns_of(ds["model_ratio_history"]["fields"]), pointers(ratio_rows),
                    ds["model_ratio_history"]["description"]);
    file.commit();
}

int Table::index(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == name) return static_cast<int>(i);
    return -1;
}

std::string read_root_attribute(const std::string& file, const std::string& name) {
    h5::Handle f = h5::open_file_read(file);
    return h5::read_attribute_text(f.get(), name);
}

Table read_table(const std::string& file, const std::string& dataset) {
    h5::Handle f = h5::open_file_read(file);
    if (!h5::exists(f.get(), dataset))
        throw std::runtime_error(fmt::format("{} has no table /{}", file, dataset));
    h5::Handle ds(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
    h5::Handle type(H5Dget_type(ds.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_COMPOUND) throw std::runtime_error("/" + dataset + " is not a table");
    h5::Handle space(H5Dget_space(ds.get()), H5Sclose);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    json units = json::object(), descriptions = json::object();
    if (H5Aexists(ds.get(), "units") > 0) units = json::parse(h5::read_string_attribute(ds.get(), "units"));
    if (H5Aexists(ds.get(), "descriptions") > 0) descriptions = json::parse(h5::read_string_attribute(ds.get(), "descriptions"));

    Table t;
    t.rows = n;
    const int members = H5Tget_nmembers(type.get());
    for (int m = 0; m < members; ++m) {
        char* raw = H5Tget_member_name(type.get(), static_cast<unsigned>(m));
        const std::string name = raw;
        H5free_memory(raw);
        h5::Handle mt(H5Tget_member_type(type.get(), static_cast<unsigned>(m)), H5Tclose);
        const H5T_class_t cls = H5Tget_class(mt.get());
        Column c{name, cls == H5T_STRING ? fmt::format("string{}", H5Tget_size(mt.get()))
                                         : (cls == H5T_INTEGER ? "int64" : "float64"),
                 units.value(name, ""), descriptions.value(name, "")};
        // Read this one field through a one-member compound.
        if (cls == H5T_STRING) {
            const std::size_t len = H5Tget_size(mt.get());
            h5::Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(st.get(), len);
            H5Tset_strpad(st.get(), H5T_STR_NULLPAD);
            h5::Handle one(H5Tcreate(H5T_COMPOUND, len), H5Tclose);
            H5Tinsert(one.get(), name.c_str(), 0, st.get());
            std::vector<char> buf(len * n + 1, 0);
            if (n > 0) H5Dread(ds.get(), one.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
            std::vector<std::string> col;
            for (hsize_t r = 0; r < n; ++r) {
                std::string s(buf.data() + r * len, len);
                s.resize(std::strlen(s.c_str()));
                col.push_back(s);
            }
            t.strings.push_back(std::move(col));
            t.numbers.emplace_back();
        } else {
            h5::Handle one(H5Tcreate(H5T_COMPOUND, 8), H5Tclose);
            H5Tinsert(one.get(), name.c_str(), 0, H5T_NATIVE_DOUBLE);
            std::vector<double> col(n);
            if (n > 0) H5Dread(ds.get(), one.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, col.data());
            t.numbers.push_back(std::move(col));
            t.strings.emplace_back();
        }
        t.columns.push_back(std::move(c));
    }
    return t;
}

}  // namespace hxtube
