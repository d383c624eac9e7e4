// What `hxtube run` reports: the summary as JSON and the run file (HDF5).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hxtube/analyses/single_run.hpp"
#include "run_config.hpp"

namespace hxtube {

// The most history rows a run may plan (planned steps / output.history_every): its histories are
// held in memory until the file is written, 16 doubles a row.
inline constexpr double kMaxHistoryRows = 2.5e7;

// Throws ConfigError at /output/history_every if the run's history would exceed kMaxHistoryRows.
void check_history_size(const RunSpec& spec);

// The summary of `hxtube run --json` and the run file: the metrics (support 0's, and every
// support's), status, steps; step_rate only for a fixed-step scheme (null for an adaptive one,
// whose error control sets its steps).
nlohmann::json run_summary(const RunResult& r, const RunSpec& spec);

// /history/<column> datasets (with units), /impacts table, and the resolved config and the
// summary as JSON string attributes of the root.
void write_run_file(const std::string& path, const RunConfig& cfg, const RunResult& r);

}  // namespace hxtube
