// Thin RAII layer over the HDF5 C API: just what hxtube's files need.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hxtube::h5 {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer c);
    Handle(Handle&& o) noexcept;
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle();
    hid_t get() const { return id_; }
    // Gives up ownership (the caller closes it and checks the result).
    hid_t release() {
        const hid_t id = id_;
        id_ = -1;
        return id;
    }
    explicit operator bool() const { return id_ >= 0; }

private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

Handle create_file(const std::string& path);
Handle open_file_read(const std::string& path);
Handle create_group(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& name);

void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, std::int64_t value);
// A 1-D attribute of fixed-length UTF-8 strings (h5py reads it as a numpy array of bytes).
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values);
std::string read_string_attribute(hid_t obj, const std::string& name);
// A 1-D attribute of fixed-length strings; empty when it is missing or not one.
std::vector<std::string> read_string_array_attribute(hid_t obj, const std::string& name);
// Any scalar attribute as text (integers and floats printed).
std::string read_attribute_text(hid_t obj, const std::string& name);

// Creation properties of a 1-D dataset of `rows` records of `row_bytes`: chunked with a
// Fletcher-32 checksum per chunk, so that a damaged file fails to read instead of giving wrong
// numbers (the metadata has its own checksums in the 1.8 format), optionally compressed.
Handle checksummed(hsize_t rows, std::size_t row_bytes, bool compress = false);

// A 1-D double dataset with its `units` and `description` attributes.
void write_column(hid_t parent, const std::string& name, const std::vector<double>& data,
                  const std::string& units, const std::string& description);

// A 1-D dataset of fixed-length strings with its `description` attribute (h5py reads bytes).
void write_string_column(hid_t parent, const std::string& name, const std::vector<std::string>& data,
                         const std::string& description);

// The names of a group's links, in name order.
std::vector<std::string> children(hid_t group);
// A 1-D numeric dataset read as doubles, or a 1-D string dataset (`strings` true); throws
// std::runtime_error if it is neither.
struct ColumnData {
    std::vector<double> numbers;
    std::vector<std::string> strings;
    bool is_string = false;
    std::string units, description;  // its attributes, empty when missing
};
ColumnData read_column(hid_t parent, const std::string& name);

// Makes `scale` (a 1-D dataset of `parent`, e.g. the time) the dimension scale of every
// other 1-D dataset of `parent` with its length: xarray and HDFView then show it as their axis.
void attach_scale(hid_t parent, const std::string& scale);

// Writes `path` through `path.partial` and renames on success: a reader never sees half a file.
class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();  // removes the partial file unless committed
    hid_t id() const { return file_.get(); }
    void commit();

private:
    std::string path_, partial_;
    Handle file_;
    bool committed_ = false;
};

}  // namespace hxtube::h5
