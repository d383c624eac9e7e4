#include "h5.hpp"

#include <hdf5_hl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hxtube::h5 {

namespace {
hid_t check(hid_t id, const std::string& what) {
    if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
    return id;
}
void check(herr_t status, const char* what, const std::string& name) {
    if (status < 0) throw std::runtime_error(std::string("HDF5: cannot ") + what + " " + name);
}
}  // namespace

Handle::Handle(hid_t id, Closer c) : id_(id), close_(c) {}
Handle::Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        if (id_ >= 0 && close_) close_(id_);
        id_ = o.id_; close_ = o.close_; o.id_ = -1;
    }
    return *this;
}
Handle::~Handle() {
    if (id_ >= 0 && close_) close_(id_);
}

Handle create_file(const std::string& path) {
    // The 1.8 file format: attributes over 64 KiB (a large sweep's config) go into dense
    // storage instead of failing; h5py and every HDF5 since 1.8 read it.
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    return {check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "create " + path), H5Fclose};
}

Handle open_file_read(const std::string& path) {
    return {check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path), H5Fclose};
}

Handle create_group(hid_t parent, const std::string& name) {
    return {check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name),
            H5Gclose};
}

bool exists(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), value.empty() ? 1 : value.size());
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "create attribute " + name), H5Aclose);
    check(H5Awrite(attr.get(), type.get(), value.empty() ? "" : value.data()), "write attribute", name);
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
    // Fixed-length: variable-length strings live in the global heap, where one flipped bit
    // crashes the HDF5 library on reading instead of failing a checksum.
    std::size_t len = 1;
    for (const std::string& v : values) len = std::max(len, v.size());
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), len);
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    const hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle attr(check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "create attribute " + name), H5Aclose);
    std::vector<char> buf(len * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(buf.data() + i * len, values[i].data(), values[i].size());
    check(H5Awrite(attr.get(), type.get(), buf.data()), "write attribute", name);
}

template <class T>
static void write_scalar_attribute(hid_t obj, const std::string& name, hid_t type, T value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(check(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "create attribute " + name), H5Aclose);
    check(H5Awrite(attr.get(), type, &value), "write attribute", name);
}

void write_attribute(hid_t obj, const std::string& name, double value) {
    write_scalar_attribute(obj, name, H5T_NATIVE_DOUBLE, value);
}
void write_attribute(hid_t obj, const std::string& name, std::int64_t value) {
    write_scalar_attribute(obj, name, H5T_NATIVE_INT64, value);
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
    Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (H5Tis_variable_str(type.get()) > 0) {
        Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem.get(), H5T_VARIABLE);
        char* s = nullptr;
        check(H5Aread(attr.get(), mem.get(), &s), "read attribute", name);
        std::string out = s ? s : "";
        H5free_memory(s);
        return out;
    }
    std::string out(H5Tget_size(type.get()), '\0');
    check(H5Aread(attr.get(), type.get(), out.data()), "read attribute", name);
    while (!out.empty() && out.back() == '\0') out.pop_back();
    return out;
}

std::vector<std::string> read_string_array_attribute(hid_t obj, const std::string& name) {
    if (H5Aexists(obj, name.c_str()) <= 0) return {};
    Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    Handle space(H5Aget_space(attr.get()), H5Sclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_ndims(space.get()) != 1) return {};
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    const std::size_t len = H5Tget_size(type.get());
    // Variable-length strings are not hxtube's (see write_attribute); a size beyond any
    // table's is a damaged header.
    if (H5Tis_variable_str(type.get()) > 0 || n > (1u << 16) || len > (1u << 16)) return {};
    std::vector<std::string> out;
    std::vector<char> buf(len * n + 1, '\0');
    check(H5Aread(attr.get(), type.get(), buf.data()), "read attribute", name);
    for (hsize_t i = 0; i < n; ++i) {
        std::string s(buf.data() + i * len, len);
        s.resize(std::strlen(s.c_str()));
        out.push_back(std::move(s));
    }
    return out;
}

std::string read_attribute_text(hid_t obj, const std::string& name) {
    Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    switch (H5Tget_class(type.get())) {
        case H5T_INTEGER: {
            std::int64_t v = 0;
            check(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), "read attribute", name);
            return std::to_string(v);
        }
        case H5T_FLOAT: {
            double v = 0;
            check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "read attribute", name);
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.17g", v);
            return buf;
        }
        default: return read_string_attribute(obj, name);
    }
}

Handle checksummed(hsize_t rows, std::size_t row_bytes, bool compress) {
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (rows > 0) {
        // Chunks of at most about 4 MiB (HDF5's limit is 4 GiB).
        const hsize_t chunk = std::clamp<hsize_t>((4u << 20) / std::max<std::size_t>(row_bytes, 1), 1, rows);
        check(H5Pset_chunk(dcpl.get(), 1, &chunk), "set chunk", "");
        if (compress) check(H5Pset_deflate(dcpl.get(), 4), "set deflate", "");
        check(H5Pset_fletcher32(dcpl.get()), "set fletcher32", "");
    }
    return dcpl;
}

void write_column(hid_t parent, const std::string& name, const std::vector<double>& data,
                  const std::string& units, const std::string& description) {
    const hsize_t n = data.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    const Handle dcpl = checksummed(n, sizeof(double), true);
    Handle ds(check(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                               H5P_DEFAULT), "create dataset " + name), H5Dclose);
    if (n > 0) check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write", name);
    write_attribute(ds.get(), "units", units);
    write_attribute(ds.get(), "description", description);
}

void write_string_column(hid_t parent, const std::string& name, const std::vector<std::string>& data,
                         const std::string& description) {
    std::size_t len = 1;
    for (const std::string& v : data) len = std::max(len, v.size());
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), len);
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    std::vector<char> buf(len * data.size(), 0);
    for (std::size_t i = 0; i < data.size(); ++i) std::memcpy(buf.data() + i * len, data[i].data(), data[i].size());
    const hsize_t n = data.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    const Handle dcpl = checksummed(n, len);
    Handle ds(check(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                    "create dataset " + name), H5Dclose);
    if (n > 0) check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "write", name);
    write_attribute(ds.get(), "description", description);
}

std::vector<std::string> children(hid_t group) {
    H5G_info_t info{};
    check(H5Gget_info(group, &info), "list", "a group");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        check(static_cast<herr_t>(n < 0 ? -1 : 0), "list", "a group");
        std::string name(static_cast<std::size_t>(n) + 1, '\0');
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(n));
        names.push_back(std::move(name));
    }
    return names;
}

ColumnData read_column(hid_t parent, const std::string& name) {
    Handle ds(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(space.get()) != 1 || H5Sget_simple_extent_dims(space.get(), &n, nullptr) != 1)
        throw std::runtime_error(name + " is not a 1-D dataset");
    Handle type(H5Dget_type(ds.get()), H5Tclose);
    ColumnData c;
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_STRING && H5Tis_variable_str(type.get()) <= 0) {
        const std::size_t len = H5Tget_size(type.get());
        Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem.get(), len);
        H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
        std::vector<char> buf(len * n + 1, 0);
        if (n > 0) check(H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "read", name);
        for (hsize_t i = 0; i < n; ++i) c.strings.emplace_back(buf.data() + i * len, strnlen(buf.data() + i * len, len));
        c.is_string = true;
    } else if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
        c.numbers.resize(n);
        if (n > 0) check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.numbers.data()), "read", name);
    } else {
        throw std::runtime_error(name + " is neither numbers nor strings");
    }
    for (auto [attr, into] : {std::pair{"units", &c.units}, std::pair{"description", &c.description}})
        if (H5Aexists(ds.get(), attr) > 0) *into = read_string_attribute(ds.get(), attr);
    return c;
}

void attach_scale(hid_t parent, const std::string& scale) {
    auto length = [](hid_t ds) {
        Handle space(H5Dget_space(ds), H5Sclose);
        hsize_t n = 0;
        return H5Sget_simple_extent_ndims(space.get()) == 1 && H5Sget_simple_extent_dims(space.get(), &n, nullptr) == 1
                   ? n : hsize_t(-1);
    };
    Handle axis(check(H5Dopen2(parent, scale.c_str(), H5P_DEFAULT), "open dataset " + scale), H5Dclose);
    check(H5DSset_scale(axis.get(), scale.c_str()), "make a dimension scale of", scale);
    H5G_info_t info{};
    check(H5Gget_info(parent, &info), "list", scale);
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        char name[256] = {0};
        if (H5Lget_name_by_idx(parent, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0 ||
            scale == name)
            continue;
        Handle ds(check(H5Dopen2(parent, name, H5P_DEFAULT), std::string("open dataset ") + name), H5Dclose);
        if (length(ds.get()) == length(axis.get()))
            check(H5DSattach_scale(ds.get(), axis.get(), 0), "attach the scale to", name);
    }
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    file_ = create_file(partial_);
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        file_ = Handle();
        std::remove(partial_.c_str());
    }
}

void AtomicFile::commit() {
    // A file that did not reach the disk whole (a full disk, an I/O error) must not replace the
    // last good one: every step is checked, and the file is read back before the rename.
    const bool flushed = H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) >= 0;
    const bool closed = H5Fclose(file_.release()) >= 0;
    const bool readable = flushed && closed && H5Fis_hdf5(partial_.c_str()) > 0;
    if (!readable) throw std::runtime_error("cannot write " + path_ + " (disk full or I/O error); it is left as it was");
    std::error_code ec;
    std::filesystem::rename(partial_, path_, ec);
    if (ec) throw std::runtime_error("cannot write " + path_ + ": " + ec.message());
    committed_ = true;
}

}  // namespace hxtube::h5
