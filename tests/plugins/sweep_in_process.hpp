// A sweep run in this process, point by point through the journal's form, into a results file:
// what `hxtube sweep` writes, for plug-ins the shipped binary does not have.
#pragma once

#include <map>
#include <string>

#include "run/point_runner.hpp"
#include "run/sweep_config.hpp"
#include "storage/results_file.hpp"
#include "test_support.hpp"

namespace hxtube::test {

// Runs `plan` into the results file `name` in the plug-in tests' scratch directory; returns its path.
inline std::string sweep_in_process(const SweepPlan& plan, const std::string& name) {
    std::map<std::int64_t, PointResult> done;
    for (const SweepPoint& p : plan.points) {
        const PointResult r = point_result_from_json(to_json(run_point(plan, p)));
        done[r.id] = r;
    }
    const std::string out = scratch_in("hxtube_plugins", name).string();
    write_results_snapshot(out, plan, done, SnapshotInfo{});
    return out;
}

}  // namespace hxtube::test
