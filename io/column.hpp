// A result column declared once: its name, type, unit, description and how its value is read
// from a typed result. Tables (HDF5 compounds), rows (JSON, the journal), the `run --json`
// summary and the checked-in results schema are all made from these declarations.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hxtube {

struct Column {
    std::string name, dtype, unit, description;  // dtype: float64, int64 or stringN (N bytes)
    bool is_string() const { return dtype.rfind("string", 0) == 0; }
};

// A cell as JSON: a finite number, null for NaN (not defined at this point), or a string.
inline nlohmann::json cell(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
inline nlohmann::json cell(std::int64_t x) { return nlohmann::json(x); }
inline nlohmann::json cell(const std::string& s) { return nlohmann::json(s); }

// A column and its reader from a result of type R.
template <class R>
struct ColumnOf {
    Column column;
    std::function<nlohmann::json(const R&)> read;
};

template <class R>
ColumnOf<R> float_column(std::string name, std::string unit, std::string description, std::function<double(const R&)> f) {
    return {{std::move(name), "float64", std::move(unit), std::move(description)}, [f](const R& r) { return cell(f(r)); }};
}

template <class R>
ColumnOf<R> int_column(std::string name, std::string description, std::function<std::int64_t(const R&)> f) {
    return {{std::move(name), "int64", "1", std::move(description)}, [f](const R& r) { return cell(f(r)); }};
}

template <class R>
ColumnOf<R> string_column(std::string name, std::size_t bytes, std::string description, std::function<std::string(const R&)> f) {
    return {{std::move(name), "string" + std::to_string(bytes), "", std::move(description)},
            [f](const R& r) { return cell(f(r)); }};
}

template <class R>
std::vector<Column> columns_of(const std::vector<ColumnOf<R>>& decl) {
    std::vector<Column> out;
    for (const ColumnOf<R>& d : decl) out.push_back(d.column);
    return out;
}

// The declared columns of `r` into a JSON object row.
template <class R>
void fill_row(nlohmann::json& row, const std::vector<ColumnOf<R>>& decl, const R& r) {
    for (const ColumnOf<R>& d : decl) row[d.column.name] = d.read(r);
}

}  // namespace hxtube
