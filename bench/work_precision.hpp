// Work-precision measurement: each integration scheme over a range of steps (or tolerances)
// against a much tighter run of the reference scheme (SchemeTraits::reference), error of the
// wear-relevant results against CPU time.
#pragma once

#include <string>
#include <vector>

#include "hxtube/analyses/frequency_response.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "hxtube/time/scheme.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

struct WorkPrecisionPoint {
    std::string scheme;                // scheme_label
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

// What a case runs: every fixed-step scheme at every step, every adaptive scheme at every
// tolerance with one largest step, and the reference scheme at reference_rtol (and at half that,
// to show that it is converged).
struct WorkPrecisionGrid {
    std::vector<double> dts;
    std::vector<double> rtols;
    double adaptive_max_step_s = 8e-6;
    double reference_rtol = 1e-11;
};

struct WorkPrecisionCase {
    std::string name;
    // The reference: this scheme at this largest step and tolerance.
    std::string reference_scheme;
    double reference_dt_s = 0, reference_rtol = 0;
    // How much the reference itself moves when its step is halved, relative, on the quantity
    // with the largest such change: must be far below the smallest error reported.
    double reference_self_change = NAN;
    std::vector<WorkPrecisionPoint> points;
};

// A scheme as the points name it: its name, the paper's marked "(paper)".
std::string scheme_label(const SchemeTraits& t);

// A transient case: errors in the peak forces, the wear work rate, the first contact's entry
// and exit times and the trajectory.
WorkPrecisionCase work_precision_transient(const std::string& name, const RunSpec& spec, const WorkPrecisionGrid& g,
                                           int repeats);

// A frequency-response case: errors in zeta and the resonant frequency.
WorkPrecisionCase work_precision_frequency(const std::string& name, const RunSpec& spec,
                                           const FrequencyResponseOptions& o, const WorkPrecisionGrid& g, int repeats);

// CPU time at which `error` of one scheme reaches `target`, by log-log interpolation between
// the points around it; its cheapest point's (an upper bound) when that is there already; NaN
// when the curve does not reach it.
double cpu_at_error(const WorkPrecisionCase& c, const std::string& scheme, double WorkPrecisionPoint::*error,
                    double target);

}  // namespace hxtube
