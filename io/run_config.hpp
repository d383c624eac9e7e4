// The run configuration (docs/CONFIG.md): JSON to a RunSpec, with the resolved document.
#pragma once

#include <nlohmann/json.hpp>

#include "config_reader.hpp"
#include "hxtube/tubes/run_spec.hpp"

namespace hxtube {

struct RunConfig {
    RunSpec spec;
    nlohmann::json resolved;  // every parameter as used, defaults filled in
    UnitMap units;            // the unit of every number, by JSON pointer
};

// Throws ConfigError on the first problem, naming its JSON pointer.
RunConfig parse_run_config(const nlohmann::json& doc);

// The keys of a sweep config that a run config never has: a document with any is a sweep's.
inline constexpr const char* kSweepConfigKeys[] = {"analyses", "axes", "base", "base_config", "tubes"};

}  // namespace hxtube
