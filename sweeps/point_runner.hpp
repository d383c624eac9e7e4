// One sweep point: runs the requested analyses and returns its row of the results table.
// A numerical failure is a result (status "failed" with its reason), not an exception.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "sweep_config.hpp"

namespace hxtube {

struct PointResult {
    std::int64_t id = 0;
    nlohmann::json row;  // column name -> number or string, every column of /points
    std::vector<FrequencyPoint> curve;
    std::vector<ImpactRecord> impacts;
    std::vector<ModelRatioSample> ratio_history;
    nlohmann::json supports = nlohmann::json::array();  // rows of /supports (finite-element tube)
};

PointResult run_point(const SweepPlan& plan, const SweepPoint& point);

// Exact round trip through JSON (doubles print shortest-exact; NaN as null).
nlohmann::json to_json(const PointResult& r);
PointResult point_result_from_json(const nlohmann::json& j);

}  // namespace hxtube
