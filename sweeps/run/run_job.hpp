// One tube as `hxtube run` (and the Python `hxtube.run`) runs it: the config checked against
// the work caps, the output checked before any work, the run, its file and its summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "run_config.hpp"

namespace hxtube {

// A run's planned steps against `max_steps` (names /integration/duration_s) and its history
// against memory (/output/history_every); throws ConfigError, returns the planned steps.
double check_run_work(const RunSpec& spec, double max_steps);

// Runs the config `doc` into the run file `out`; returns the run summary (run_summary). An
// existing `out` is a ConfigError (naming --out) unless `force`.
nlohmann::json run_job(const nlohmann::json& doc, const std::string& out, double max_steps, bool force);

}  // namespace hxtube
