// Stepped-sine frequency response of the 2-DOF tube (the paper's section 4.3.1, Fig. 6 and 7):
// each frequency is run to a detected steady state, warm-started from the nearest frequency
// below it, and the equivalent damping ratio comes from the half-power points, eq. (22).
#pragma once

#include <string>
#include <vector>

#include "hxtube/single_run.hpp"

namespace hxtube {

struct FrequencyResponseOptions {
    double f_start_Hz = 75.0, f_stop_Hz = 95.0;
    int num = 21;                 // evenly spaced frequencies of the first pass
    int refine_levels = 3;        // bisections of the intervals at the peak and half-power points
    int excitation_index = 0;     // the harmonic whose frequency is stepped
    int block_cycles = 5;         // amplitude measured over blocks of this many cycles
    // Steady: the last steady_blocks + 1 block amplitudes all lie within steady_rtol of one
    // another (max - min <= steady_rtol x amplitude). Several blocks, so that two blocks that
    // agree by chance on the slow beat of a decaying transient do not pass, nor a slow trend.
    double steady_rtol = 1e-3;
    int steady_blocks = 5;
    int min_cycles = 10, max_cycles = 600;
};

struct FrequencyPoint {
    double frequency_Hz = 0;
    double amplitude_m = 0;       // half the peak-to-peak displacement along the excitation
    int cycles = 0;
    bool steady = false;
};

struct FrequencyResponse {
    std::vector<FrequencyPoint> curve;  // sorted by frequency
    double resonant_frequency_Hz = NAN, peak_amplitude_m = NAN;
    double half_power_low_Hz = NAN, half_power_high_Hz = NAN, zeta = NAN;
    // "ok", or why zeta is not measurable (a half-power point outside the band, no steady state)
    std::string zeta_status = "ok";
    StepStatus status = StepStatus::ok;
    std::int64_t steps = 0;
    std::int64_t evaluations = 0;  // force evaluations
};

FrequencyResponse frequency_response(const RunSpec& base, const FrequencyResponseOptions& o);

// The most steps these options can take: every frequency of the first pass and of the
// refinements (at most kMaxRefinedPerLevel each) run to max_cycles at the lowest frequency's
// steps per cycle (a lower bound for an adaptive scheme's steps there).
double planned_steps(const RunSpec& base, const FrequencyResponseOptions& o);

// eq. (22) on a measured curve: resonance by a parabola through the highest point and its
// neighbours, half-power points by linear interpolation. Exposed for tests.
void half_power_damping(FrequencyResponse& fr);

}  // namespace hxtube
