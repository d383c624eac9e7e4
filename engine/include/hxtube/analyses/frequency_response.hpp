// Frequency response of the 2-DOF tube (the paper's section 4.3.1, Fig. 6 and 7) and the
// equivalent damping ratio from the half-power points, eq. (22), by one of two methods:
// - stepped sine: each frequency run to a detected steady state, warm-started from the nearest
//   frequency below it (an upward sweep) or above it (downward), on a grid refined at the peak
//   and half-power points;
// - shooting: the periodic orbits by Newton on the period map (periodic_orbit.hpp), followed in
//   frequency by pseudo-arclength continuation (so folds are passed), with their Floquet
//   stability, the peak and half-power points located on the branch by root finding.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hxtube/analyses/half_power.hpp"
#include "hxtube/analyses/periodic_orbit.hpp"
#include "hxtube/time/integrate.hpp"
#include "hxtube/time/integrator.hpp"
#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

enum class FrequencyMethod { stepped_sine, shooting };

struct FrequencyResponseOptions {
    FrequencyMethod method = FrequencyMethod::stepped_sine;
    double f_start_Hz = 75.0, f_stop_Hz = 95.0;
    int num = 21;                 // evenly spaced frequencies of the first pass
    int refine_levels = 3;        // bisections of the intervals at the peak and half-power points
    bool downward = false;        // stepped sine: each frequency from the one above it
    int excitation_index = 0;     // the harmonic whose frequency is stepped
    int block_cycles = 5;         // amplitude measured over blocks of this many cycles
    // Steady: the last steady_blocks + 1 block amplitudes all lie within steady_rtol of one
    // another (max - min <= steady_rtol x amplitude). Several blocks, so that two blocks that
    // agree by chance on the slow beat of a decaying transient do not pass, nor a slow trend.
    double steady_rtol = 1e-3;
    int steady_blocks = 5;
    int min_cycles = 10, max_cycles = 600;
    // Shooting: Newton's settings, and the continuation's largest step in units where the
    // band is num - 1 long (each state in its typical scale): the branch has at least num points.
    ShootingOptions shooting;
    double max_arclength_step = 1.0;
    int max_branch_points = 400;
};

struct FrequencyPoint {
    double frequency_Hz = 0;
    double amplitude_m = 0;       // half the peak-to-peak displacement along the excitation
    int cycles = 0;               // excitation periods integrated for this point
    bool steady = false;          // a detected steady state, or a converged periodic orbit
    // 1 stable, 0 unstable (Floquet), -1 unknown (a time-marched point that did not settle).
    // A settled stepped-sine point is an attractor, so stable.
    int stable = -1;
    double max_multiplier = NAN;  // largest Floquet multiplier modulus (shooting only)
    double arclength = NAN;       // position along the continued branch (shooting only)
    std::string method = "stepped_sine";  // "shooting", or "time_marching" where Newton failed
};

struct FrequencyResponse {
    std::vector<FrequencyPoint> curve;  // sorted by frequency
    double resonant_frequency_Hz = NAN, peak_amplitude_m = NAN;
    double half_power_low_Hz = NAN, half_power_high_Hz = NAN, zeta = NAN;
    // "ok", or why zeta is not measurable (a half-power point outside the band, no steady state)
    std::string zeta_status = "ok";
    // Shooting: where the branch folds, the frequencies at which an upward and a downward
    // stepped sine would jump (NaN: no fold), zeta on the branch a downward sweep follows
    // (zeta is the upward one's), the first frequency where a multiplier passes -1 (period
    // doubling; the period-1 branch is followed on), on the half-period map the first where the
    // symmetric orbit turns unstable to asymmetric ones (symmetry breaking; the symmetric branch
    // is followed on), and the points time-marched instead.
    double fold_upward_Hz = NAN, fold_downward_Hz = NAN, zeta_downward = NAN, period_doubling_Hz = NAN;
    double symmetry_breaking_Hz = NAN;
    int folds = 0, fallbacks = 0;
    StepStatus status = StepStatus::ok;
    std::int64_t steps = 0;
    std::int64_t evaluations = 0;  // force evaluations
};

FrequencyResponse frequency_response(const RunSpec& base, const FrequencyResponseOptions& o);

// One frequency time-marched from `from`, restarted at t0, until the block amplitude settles.
struct SettledFrequency {
    FrequencyPoint point;
    Trajectory<Tube2Dof> end;
    IntegrateResult run;
    std::int64_t evaluations = 0;
};
SettledFrequency settle_frequency(const RunSpec& base, const FrequencyResponseOptions& o, double f,
                                  Trajectory<Tube2Dof> from, double t0 = 0.0);

// The shooting method (frequency_continuation.cpp).
FrequencyResponse shooting_response(const RunSpec& base, const FrequencyResponseOptions& o);

// RK4 steps per period on a shooting branch: the configured step's count at the band's lowest
// frequency, held along the branch.
int steps_per_period(const RunSpec& base, const FrequencyResponseOptions& o);

// The most steps these options can take: every frequency of the first pass and of the
// refinements (at most kMaxRefinedPerLevel each) run to max_cycles at the lowest frequency's
// steps per cycle (a lower bound for an adaptive scheme's steps there). Shooting: every branch
// point with max_newton iterations and six differenced periods, an estimate (a fallback
// time-marches up to max_cycles more, the peak and half-power points add a few points).
double planned_steps(const RunSpec& base, const FrequencyResponseOptions& o);

// Sets fr's resonance, half-power points, zeta and zeta_status from h.
void set_half_power(FrequencyResponse& fr, const HalfPower& h);

}  // namespace hxtube
