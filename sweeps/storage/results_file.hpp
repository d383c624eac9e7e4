// The sweep results file (layout: results_layout.hpp, results_schema/sweep_results.json) and a generic
// reader of its compound tables for `hxtube query` and `hxtube fit-fmod`.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/point_runner.hpp"
#include "storage/results_layout.hpp"

namespace hxtube {

// Writes the whole file through a temporary and a rename: readers only ever see a complete one.
void write_results_snapshot(const std::string& path, const SweepPlan& plan,
                            const std::map<std::int64_t, PointResult>& done, SnapshotInfo info);

struct Table {
    std::vector<Column> columns;
    std::vector<std::vector<double>> numbers;       // per column (NaN for string columns)
    std::vector<std::vector<std::string>> strings;  // per column (empty for numeric columns)
    std::size_t rows = 0;
    int index(const std::string& name) const;       // -1 if absent
    bool is_string(std::size_t c) const { return columns[c].is_string(); }
};

// Reads a compound dataset of any results file; its units/descriptions from the attributes.
Table read_table(const std::string& file, const std::string& dataset);
std::string read_root_attribute(const std::string& file, const std::string& name);

}  // namespace hxtube
