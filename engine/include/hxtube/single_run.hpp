// One tube and its supports, one time run: the model's simulation, observed at every support.
#pragma once

#include <optional>
#include <vector>

#include "hxtube/beam_fe.hpp"
#include "hxtube/history.hpp"
#include "hxtube/impact_metrics.hpp"
#include "hxtube/integrate.hpp"
#include "hxtube/node_history.hpp"
#include "hxtube/run_spec.hpp"

namespace hxtube {

struct RunResult {
    IntegrateResult integration;
    ImpactMetrics metrics;            // the (first) support's
    std::optional<History> history;
    // Every support of a tube with support nodes (the first is also in metrics and history).
    std::vector<ImpactMetrics> support_metrics;
    std::vector<History> support_histories;
    std::vector<NodeHistory> node_histories;  // the nodes FeTubeSpec::history_nodes asks for
    std::optional<Modes> modes;  // of a finite-element tube, as the run used them
    double wall_time_s = 0;
    bool ok() const { return integration.status == StepStatus::ok; }
};

RunResult run_single(const RunSpec& spec);

}  // namespace hxtube
