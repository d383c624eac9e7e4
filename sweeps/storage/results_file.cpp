#include "storage/results_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include "config_reader.hpp"
#include "h5.hpp"
#include "hxtube/core/invariant.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

std::size_t string_size(const std::string& dtype) { return std::stoul(dtype.substr(6)); }

std::size_t field_size(const Column& c) {
    return c.dtype == "float64" || c.dtype == "int64" ? 8 : string_size(c.dtype);
}

// One cell into its record slot: null is NaN for floats, -1 for integers, "" for strings.
void put(unsigned char* at, const Column& c, const json& v) {
    if (c.dtype == "float64") {
        const double x = v.is_number() ? v.get<double>() : NAN;
        std::memcpy(at, &x, 8);
    } else if (c.dtype == "int64") {
        const std::int64_t x = v.is_number() ? v.get<std::int64_t>() : -1;
        std::memcpy(at, &x, 8);
    } else {
        const std::string s = v.is_string() ? v.get<std::string>() : "";
        std::memcpy(at, s.data(), std::min(s.size(), field_size(c)));
    }
}

// A compound dataset; each row is a JSON object holding every column by name, or a JSON array
// of the columns in order (an internal invariant: a missing cell is a programming error).
void write_table(hid_t parent, const std::string& name, const std::vector<Column>& cols,
                 const std::vector<const json*>& rows, const std::string& description) {
    std::size_t size = 0;
    std::vector<std::size_t> offset;
    for (const Column& c : cols) { offset.push_back(size); size += field_size(c); }
    h5::Handle type(H5Tcreate(H5T_COMPOUND, size), H5Tclose);
    std::vector<h5::Handle> strings;
    for (std::size_t i = 0; i < cols.size(); ++i) {
        hid_t t = cols[i].dtype == "float64" ? H5T_IEEE_F64LE : H5T_STD_I64LE;
        if (cols[i].is_string()) {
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
        const json& row = *rows[r];
        HXTUBE_INVARIANT(!row.is_array() || row.size() == cols.size(), "a table row has a cell per column: /" + name);
        for (std::size_t i = 0; i < cols.size(); ++i) {
            HXTUBE_INVARIANT(!row.is_object() || row.contains(cols[i].name), "a row of /" + name + " has " + cols[i].name);
            put(rec + offset[i], cols[i], row.is_array() ? row[i] : row[cols[i].name]);
        }
    }
    const hsize_t n = rows.size();
    h5::Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    h5::Handle ds(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, h5::checksummed(n, size).get(),
                             H5P_DEFAULT), H5Dclose);
    if (!ds) throw std::runtime_error("HDF5: cannot create " + name);
    if (n > 0 && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        throw std::runtime_error("HDF5: cannot write " + name);
    std::vector<std::string> units, descriptions;
    for (const Column& c : cols) { units.push_back(c.unit); descriptions.push_back(c.description); }
    h5::write_attribute(ds.get(), "units", units);
    h5::write_attribute(ds.get(), "descriptions", descriptions);
    h5::write_attribute(ds.get(), "description", description);
}

void write_json_attribute(hid_t obj, const std::string& name, const json& v) {
    if (v.is_string()) h5::write_attribute(obj, name, v.get<std::string>());
    else if (v.is_number_integer()) h5::write_attribute(obj, name, v.get<std::int64_t>());
    else h5::write_attribute(obj, name, v.get<double>());
}

}  // namespace

void write_results_snapshot(const std::string& path, const SweepPlan& plan,
                            const std::map<std::int64_t, PointResult>& done, SnapshotInfo info) {
    h5::AtomicFile file(path);
    const hid_t root = file.id();
    std::vector<const json*> rows;
    info.points_done = static_cast<std::int64_t>(done.size());
    info.points_failed = 0;
    for (const auto& [id, r] : done) {
        rows.push_back(&r.out.row);
        info.points_failed += !r.out.failure.empty();
    }
    for (const RootAttribute& a : root_attributes()) write_json_attribute(root, a.name, a.value(plan, info));
    write_table(root, "points", point_columns(plan), rows, kPointsDescription);
    for (const TableSpec& t : plan_tables(plan)) {
        std::vector<const json*> trows;
        for (const auto& [id, r] : done)
            if (auto it = r.out.tables.find(t.name); it != r.out.tables.end())
                for (const json& row : it->second) trows.push_back(&row);
        write_table(root, t.name, t.columns, trows, t.description);
    }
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

namespace {

// Every table is written whole. A chunk index damaged so that a chunk seems unwritten (its
// entry lost, or moved to another offset) would read as the fill value, zeros, past the
// checksums, which guard only what is stored: every chunk of the table must be in the index.
bool fully_stored(hid_t ds, hsize_t rows, hid_t type) {
    h5::Handle dcpl(H5Dget_create_plist(ds), H5Pclose);
    if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return H5Dget_storage_size(ds) >= rows * H5Tget_size(type);
    hsize_t chunk = 0, stored = 0;
    if (H5Pget_chunk(dcpl.get(), 1, &chunk) != 1 || chunk == 0) return false;
    h5::Handle space(H5Dget_space(ds), H5Sclose);
    if (H5Dget_num_chunks(ds, space.get(), &stored) < 0) return false;
    std::vector<bool> covered((rows + chunk - 1) / chunk, false);
    for (hsize_t i = 0; i < stored; ++i) {
        hsize_t offset = 0;
        haddr_t address = 0;
        unsigned mask = 0;
        if (H5Dget_chunk_info(ds, space.get(), i, &offset, &mask, &address, nullptr) < 0) return false;
        if (offset % chunk != 0 || offset >= rows) return false;
        covered[offset / chunk] = true;
    }
    return std::all_of(covered.begin(), covered.end(), [](bool c) { return c; });
}

// A dataset of a results file opened as a whole 1-D compound table.
struct OpenTable {
    h5::Handle file, ds, type;
    hsize_t rows = 0;
};

OpenTable open_table(const std::string& file, const std::string& dataset) {
    // A FIFO or device would block or never end; only regular HDF5 files are opened.
    if (!std::filesystem::is_regular_file(file) || H5Fis_hdf5(file.c_str()) <= 0)
        throw std::runtime_error(fmt::format("{} is not an HDF5 results file", file));
    OpenTable t;
    t.file = h5::open_file_read(file);
    if (!h5::exists(t.file.get(), dataset))
        throw std::runtime_error(fmt::format("{} has no table /{}", file, dataset));
    t.ds = h5::Handle(H5Dopen2(t.file.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
    t.type = h5::Handle(H5Dget_type(t.ds.get()), H5Tclose);
    if (H5Tget_class(t.type.get()) != H5T_COMPOUND) throw std::runtime_error("/" + dataset + " is not a table");
    h5::Handle space(H5Dget_space(t.ds.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(space.get()) != 1) throw std::runtime_error("/" + dataset + " is not a 1-D table");
    H5Sget_simple_extent_dims(space.get(), &t.rows, nullptr);
    if (t.rows > 0 && !fully_stored(t.ds.get(), t.rows, t.type.get()))
        throw std::runtime_error(fmt::format("/{} in {} is damaged: part of its data is missing", dataset, file));
    return t;
}

// One entry per field, in field order; another program's table may lack it, or have something
// else under that name (then the texts are empty).
std::vector<std::string> per_field(hid_t ds, const char* name, int members) {
    std::vector<std::string> v = h5::read_string_array_attribute(ds, name);
    if (v.size() != static_cast<std::size_t>(members)) v.assign(static_cast<std::size_t>(members), "");
    return v;
}

// One field of every row, read through a one-member compound of `member`, `size` bytes a row.
void read_field(const OpenTable& t, hid_t xfer, const std::string& dataset, const std::string& name, hid_t member,
                std::size_t size, void* out) {
    h5::Handle one(H5Tcreate(H5T_COMPOUND, size), H5Tclose);
    H5Tinsert(one.get(), name.c_str(), 0, member);
    if (t.rows > 0 && H5Dread(t.ds.get(), one.get(), H5S_ALL, H5S_ALL, xfer, out) < 0)
        throw std::runtime_error(fmt::format("cannot read /{} column {}", dataset, name));
}

std::vector<std::string> read_string_field(const OpenTable& t, hid_t xfer, const std::string& dataset,
                                           const std::string& name, std::size_t len) {
    h5::Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(st.get(), len);
    H5Tset_strpad(st.get(), H5T_STR_NULLPAD);
    std::vector<char> buf(len * t.rows + 1, 0);
    read_field(t, xfer, dataset, name, st.get(), len, buf.data());
    std::vector<std::string> col;
    for (hsize_t r = 0; r < t.rows; ++r) {
        std::string s(buf.data() + r * len, len);
        s.resize(std::strlen(s.c_str()));
        col.push_back(s);
    }
    return col;
}

std::vector<double> read_number_field(const OpenTable& t, hid_t xfer, const std::string& dataset, const std::string& name) {
    std::vector<double> col(t.rows);
    read_field(t, xfer, dataset, name, H5T_NATIVE_DOUBLE, 8, col.data());
    return col;
}

}  // namespace

Table read_table(const std::string& file, const std::string& dataset) {
    const OpenTable open = open_table(file, dataset);
    const hid_t type = open.type.get();
    const int members = H5Tget_nmembers(type);
    const std::vector<std::string> units = per_field(open.ds.get(), "units", members),
                                   descriptions = per_field(open.ds.get(), "descriptions", members);

    // The transfer buffer no larger than the table: HDF5 zeroes its default 1 MB for every field
    // read, which was three quarters of a small table's query.
    h5::Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    H5Pset_buffer(dxpl.get(), std::clamp<std::size_t>(H5Tget_size(type) * open.rows, 4096, std::size_t{1} << 20), nullptr, nullptr);

    Table t;
    t.rows = open.rows;
    for (int m = 0; m < members; ++m) {
        char* raw = H5Tget_member_name(type, static_cast<unsigned>(m));
        const std::string name = raw;
        H5free_memory(raw);
        h5::Handle mt(H5Tget_member_type(type, static_cast<unsigned>(m)), H5Tclose);
        const H5T_class_t cls = H5Tget_class(mt.get());
        if (cls != H5T_STRING && cls != H5T_INTEGER && cls != H5T_FLOAT)
            throw std::runtime_error(fmt::format("/{} column {} is neither a number nor a string", dataset, name));
        Column c{name, cls == H5T_STRING ? fmt::format("string{}", H5Tget_size(mt.get()))
                                         : (cls == H5T_INTEGER ? "int64" : "float64"),
                 units[static_cast<std::size_t>(m)], descriptions[static_cast<std::size_t>(m)]};
        if (cls == H5T_STRING) {
            t.strings.push_back(read_string_field(open, dxpl.get(), dataset, name, H5Tget_size(mt.get())));
            t.numbers.emplace_back();
        } else {
            t.numbers.push_back(read_number_field(open, dxpl.get(), dataset, name));
            t.strings.emplace_back();
        }
        t.columns.push_back(std::move(c));
    }
    return t;
}

}  // namespace hxtube
