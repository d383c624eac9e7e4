// What `hxtube run` reports: the summary as JSON and the run file (HDF5).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "run_config.hpp"

namespace hxtube {

nlohmann::json run_summary(const RunResult& r);

// /history/<column> datasets (with units), /impacts table, and the resolved config and the
// summary as JSON string attributes of the root.
void write_run_file(const std::string& path, const RunConfig& cfg, const RunResult& r);

}  // namespace hxtube
