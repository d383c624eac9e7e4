// The layout of a sweep results file, made from the analyses' column declarations: the /points
// columns of a plan, the extra tables it writes, and the whole layout as the JSON document that
// is checked in as results_schema/sweep_results.json (`hxtube schema` prints it; a test fails
// when the checked-in copy drifts).
#pragma once

#include <functional>

#include <nlohmann/json.hpp>
#include <vector>

#include "run/sweep_config.hpp"

namespace hxtube {

inline constexpr std::int64_t kResultsSchemaVersion = 3;
inline constexpr const char* kPointsDescription = "one row per finished point, sorted by point_id";

// The /points columns of a plan: leading, swept parameters, the analyses' active groups,
// trailing.
std::vector<Column> point_columns(const SweepPlan& plan);
// Throws ConfigError if a swept parameter's column would have the name of another /points
// column (an axis named "status" or "zeta").
void check_column_names(const SweepPlan& plan);
// The extra tables the plan writes (every analysis' active ones).
std::vector<TableSpec> plan_tables(const SweepPlan& plan);

// What the file's root attributes hold, for a snapshot.
struct SnapshotInfo {
    int ranks = 1, threads_per_rank = 1;
    std::int64_t slice_index = 0, slice_count = 1;  // the share of the sweep's points (sweep --slice)
    double wall_time_s = 0;
    bool complete = false;
    std::int64_t points_done = 0, points_failed = 0;
};

struct RootAttribute {
    std::string name, dtype, description;
    std::function<nlohmann::json(const SweepPlan&, const SnapshotInfo&)> value;
};
const std::vector<RootAttribute>& root_attributes();

// The layout as JSON, from every registered analysis.
nlohmann::json results_schema();

}  // namespace hxtube
