// One tube and its supports, one time run: the model's simulation, observed at every support.
#pragma once

#include <optional>
#include <vector>

#include "hxtube/observers/history.hpp"
#include "hxtube/observers/impact_metrics.hpp"
#include "hxtube/observers/response_spectrum.hpp"
#include "hxtube/time/integrate.hpp"
#include "hxtube/tubes/model_outputs.hpp"
#include "hxtube/tubes/run_spec.hpp"

namespace hxtube {

// A run's result: every support's metrics and histories, and what its model records.
struct RunResult : ModelOutputs {
    IntegrateResult integration;
    ImpactMetrics metrics;            // the (first) support's
    std::optional<History> history;
    // Every support of a tube with support nodes (the first is also in metrics and history).
    std::vector<ImpactMetrics> support_metrics;
    std::vector<History> support_histories;
    std::vector<ResponseSpectrum> spectra;  // every support's, if the spec asks for them
    double wall_time_s = 0;
    bool ok() const { return integration.status == StepStatus::ok; }
};

RunResult run_single(const RunSpec& spec);

}  // namespace hxtube
