// The tables of a run file (io/run_output.cpp writes it: one dataset per column, a group per
// table) read as `hxtube query` reads a sweep's compound tables: history, impacts,
// impact_forces, spectrum, supports, nodes, modes. A tube with supports at its nodes has its supports' rows one after another under
// a support_index column, as the sweep's /impacts and /supports have them.
#pragma once

#include <string>
#include <vector>

#include "storage/results_file.hpp"

namespace hxtube {

// A file `hxtube run` wrote (its summary attribute, no /points).
bool is_run_file(const std::string& file);
// Every table a run file can hold, in the order above; those `file` holds.
const std::vector<std::string>& run_file_table_names();
std::vector<std::string> run_file_tables(const std::string& file);
// Throws std::runtime_error for a table the file does not hold (naming those it does) or a
// damaged one.
Table read_run_table(const std::string& file, const std::string& name);

}  // namespace hxtube
