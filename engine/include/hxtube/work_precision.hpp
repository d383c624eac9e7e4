// Work-precision measurement: each integration scheme over a range of steps (or tolerances)
// against a much tighter reference run (the adaptive scheme), error of the wear-relevant results
// against CPU time.
#pragma once

#include <string>
#include <vector>

#include "hxtube/frequency_response.hpp"
#include "hxtube/single_run.hpp"

namespace hxtube {

struct WorkPrecisionPoint {
    std::string scheme;
    double dt_s = 0;                   // the step, or the adaptive scheme's largest step
    double rtol = NAN;                 // the adaptive scheme's tolerance, where swept
    double cpu_s = 0;                  // minimum over the repeats
    std::int64_t force_evaluations = 0;
    double newton_per_evaluation = 0;  // over the accepted evaluations
    // Relative errors against the reference (absolute for times, in s).
    double peak_normal = NAN, peak_tangential = NAN, wear = NAN, trajectory_l2 = NAN;
    double entry_time_s = NAN, exit_time_s = NAN;
    double zeta = NAN, resonance = NAN;  // frequency-response cases
};

struct WorkPrecisionCase {
    std::string name;
    // The reference: the adaptive scheme at this largest step (the coarsest step, at which the
    // adaptive points run too) and tolerance.
    double reference_dt_s = 0, reference_rtol = 0;
    // How much the reference itself moves when its step is halved, relative, on the quantity
    // with the largest such change: must be far below the smallest error reported.
    double reference_self_change = NAN;
    std::vector<WorkPrecisionPoint> points;
};

// A transient case: the RK4 schemes over `dts`, the adaptive one over its tolerance.
WorkPrecisionCase work_precision_transient(const std::string& name, const RunSpec& spec,
                                           const std::vector<double>& dts, int repeats);

// A frequency-response case: errors in zeta and the resonant frequency.
WorkPrecisionCase work_precision_frequency(const std::string& name, const RunSpec& spec,
                                           const FrequencyResponseOptions& o, const std::vector<double>& dts,
                                           int repeats);

// CPU time at which `error` of one scheme reaches `target`, by log-log interpolation between
// the points around it (NaN when the curve does not reach it).
double cpu_at_error(const WorkPrecisionCase& c, const std::string& scheme, double WorkPrecisionPoint::*error,
                    double target);

}  // namespace hxtube
