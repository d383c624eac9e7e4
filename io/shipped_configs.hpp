// The configs shipped in configs/, as compiled into the binary: the paper's cases for the
// benchmarks and the built-in sweep, defined once (in the JSON files users run).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_config.hpp"

namespace hxtube {

// configs/NAME as JSON (a std::logic_error if it is not shipped: a programming error).
nlohmann::json shipped_config(const std::string& name);

// The names of the shipped configs (configs/*.json and configs/bench/*.json), in path order.
std::vector<std::string> shipped_config_names();

// configs/NAME parsed as a run config; for a sweep config, its base.
RunSpec shipped_run(const std::string& name);

}  // namespace hxtube
