// A sweep into its results file as `hxtube sweep` (and the Python `hxtube.sweep`) runs it:
// rank 0 locks the output for the sweep's life; an output holding another sweep is refused, an
// interrupted one resumed (with `resume`), a complete one left as it is.
#pragma once

#include "run/sweep_runner.hpp"

namespace hxtube {

struct SweepJob {
    SweepSummary summary;
    bool was_complete = false;  // nothing computed: the output held every point already
};

// Throws ConfigError for an output it may not write (naming --out).
SweepJob run_sweep_job(const SweepPlan& plan, const SweepOptions& opt, const MpiSession& mpi);

}  // namespace hxtube
