// One sweep point: runs the plan's analyses and returns its row of /points and the rows of the
// analyses' extra tables. A numerical failure is a result (status "failed" with its reason, the
// failed analysis' columns NaN), not an exception.
#pragma once

#include <nlohmann/json.hpp>

#include "run/sweep_config.hpp"

namespace hxtube {

struct PointResult {
    std::int64_t id = 0;
    PointOutput out;
    // A stop was requested while it ran: its analyses may have ended early, so the sweep keeps
    // no part of it (a resumed sweep computes it again).
    bool interrupted = false;
};

PointResult run_point(const SweepPlan& plan, const SweepPoint& point);

// Exact round trip through JSON (doubles print shortest-exact; NaN as null): the journal and
// the messages between ranks.
nlohmann::json to_json(const PointResult& r);
PointResult point_result_from_json(const nlohmann::json& j);

}  // namespace hxtube
