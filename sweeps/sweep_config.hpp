// The sweep configuration (docs/SWEEPS.md): a base run config plus axes and/or a list of tubes,
// expanded into fully validated points before any work starts.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hxtube/frequency_response.hpp"
#include "hxtube/model_ratio.hpp"
#include "hxtube/single_run.hpp"

namespace hxtube {

struct ParameterColumn {
    std::string name;  // column in the results table
    std::string path;  // JSON pointer into the run config
    std::string unit;
};

struct SweepPoint {
    std::int64_t id = 0;
    std::int64_t tube_index = 0;
    std::vector<double> params;  // one per ParameterColumn, as resolved for this point
    RunSpec spec;
};

struct Analyses {
    bool transient = false;
    // Each transient point again at dt/2; the key metrics get an error estimate beside them.
    bool transient_error_estimate = false;
    std::optional<FrequencyResponseOptions> frequency_response;
    std::optional<ModelRatioOptions> model_ratio;
    std::vector<std::string> names() const;
};

struct SweepPlan {
    nlohmann::json config;  // as given, with "base" resolved (defaults filled in)
    std::vector<ParameterColumn> params;
    std::vector<std::string> tube_names;
    std::vector<SweepPoint> points;
    Analyses analyses;
    std::string config_hash;  // of the canonical config text: guards --resume
};

// `base_dir` resolves a "base_config" file name. Throws ConfigError naming the sweep key.
SweepPlan parse_sweep_config(const nlohmann::json& doc, const std::string& base_dir);

// The unit a key's suffix names (clearance_m -> m, K_N_per_m -> N/m; "1" when none).
std::string unit_from_key(const std::string& key);

}  // namespace hxtube
