// The stationary response of a tube to random forces: statistics with 95 % confidence
// intervals, run in batches until the named targets are known to a relative tolerance
// (docs/WEAR.md).
//
// Estimator: non-overlapping batch means. Every statistic is a ratio of two sums over batches,
// sum a_i / sum b_i (a time mean has b_i = the batch's length; a mean per impact has b_i = the
// batch's impacts), and its standard error is the ratio estimator's, from the spread of
// d_i = a_i - mean b_i. The batches are merged in pairs while the lag-1 autocorrelation of a
// target's d_i is significant (above 2 / sqrt(k) for k batches), as long as min_batches are left:
// correlated batches would make the interval too narrow. The half-width is Student's t at k - 1
// degrees of freedom times the standard error.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hxtube/observers/response_spectrum.hpp"

#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_model.hpp"

namespace hxtube {

struct RandomResponseOptions {
    double target_rel_ci95 = 0.05;  // stop when every target's half-width is below this x |mean|
    double transient_s = 1.0;       // simulated, then discarded
    double batch_s = 1.0;
    double max_duration_s = 200.0;  // simulated time in all, transient included
    int min_batches = 10;
    std::vector<std::string> targets{"wear_work_rate_W"};
    // The displacement PSD at every support over the batches (after the transient), if asked.
    std::optional<SpectrumOptions> spectrum;
};

struct Estimate {
    double mean = 0, ci95 = 0;  // the half-width of the 95 % interval (NaN: too few batches)
};

// The statistics, each with its interval.
struct RandomStatistics {
    Estimate rms_displacement_y_m, rms_displacement_z_m, rms_displacement_radial_m;
    Estimate impact_rate_per_s;
    Estimate mean_impact_force_N, rms_impact_force_N;
    Estimate peak_impact_force_N;  // the mean of the batches' largest impact peaks
    Estimate contact_time_fraction, mean_contact_force_N, rms_sliding_velocity_m_per_s;
    Estimate wear_work_rate_W;
};

struct RandomResponse {
    RandomStatistics stats;                  // the first support's (the only one of a lumped tube)
    std::vector<RandomStatistics> supports;  // every support's, in the config's order
    double simulated_s = 0;   // transient included
    std::int64_t batches = 0;       // batches of batch_s averaged
    std::int64_t batch_merge = 1;   // consecutive batches merged per batch mean (a power of 2)
    bool converged = false;
    double worst_rel_ci95 = 0;  // the largest target's half-width over |mean|
    StepStatus status = StepStatus::ok;
    std::int64_t steps = 0;
    std::int64_t evaluations = 0;  // force evaluations, the rejected and event-locating trials' too
    std::int64_t rejected = 0, events = 0;  // adaptive trials rejected, switches located
    // Every support's: the peak force of each impact of the batches, and (if asked) the PSD.
    std::vector<std::vector<double>> impact_peaks_N;
    std::vector<ResponseSpectrum> spectra;
    double batches_s = 0;  // the simulated time the batches cover
};

// What each of RandomStatistics' members is: its name (a target's, a column's), unit and meaning.
struct RandomStatistic {
    const char* name;
    const char* unit;
    const char* description;
    Estimate RandomStatistics::*field;
};
const std::vector<RandomStatistic>& random_statistics();
// The statistic names a target may be.
const std::vector<std::string>& random_statistic_names();

// The tube of `spec` (2-DOF, 6-DOF or finite-element, every loose support) under its forces;
// the run's duration is o.max_duration_s, spec.integration.duration_s is not used. The targets
// must converge at every support that has seen them.
RandomResponse random_response(const RunSpec& spec, const RandomResponseOptions& o);

// Student's t quantile t_{0.975, dof} for whole dof >= 1; exposed for tests.
double student_t975(double dof);

}  // namespace hxtube
