// The sweep configuration (docs/SWEEPS.md): a base run config plus axes and/or a list of tubes,
// expanded into fully validated points before any work starts, and the analyses to run on each.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis.hpp"

namespace hxtube {

// The most points one sweep may have: each point is validated and held in memory before any
// work starts (docs/SWEEPS.md).
inline constexpr std::size_t kMaxSweepPoints = 10'000'000;

struct ParameterColumn {
    std::string name;  // column in the results table
    std::string path;  // JSON pointer into the run config
    std::string unit;
};

struct SweepPlan {
    nlohmann::json config;  // as resolved (defaults filled in), with the base inline
    std::vector<ParameterColumn> params;
    std::vector<std::string> tube_names;
    std::vector<SweepPoint> points;
    // In run order (the registry's); each point runs all of them.
    std::vector<std::shared_ptr<const Analysis>> analyses;
    // The sweep's fingerprint: its canonical resolved config and the results layout's version
    // (results files and journals carry it; guards --resume and writing onto another's file).
    std::string config_hash;
    // The names of the active column groups (the file's `analyses` attribute).
    std::vector<std::string> analysis_names() const;
};

// `base_dir` resolves a "base_config" file name. Throws ConfigError naming the sweep key.
SweepPlan parse_sweep_config(const nlohmann::json& doc, const std::string& base_dir);

}  // namespace hxtube
