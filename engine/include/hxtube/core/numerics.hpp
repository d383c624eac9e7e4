// The engine's numerical constants in one place, each with why it has its value. Physical
// parameters are not here (they are configuration, docs/CONFIG.md); these are the tolerances,
// guards and ratios of the algorithms.
#pragma once

#include <cstdint>

namespace hxtube::numerics {

// --- Wall balance, eq. (9) (support.cpp, wall_deflection.hpp) ---
// The effective eccentricity is kept within 1 - kClosure of the wall: the film force is finite
// there (gamma ~ 1.4e-6) and the residual has long since changed sign.
inline constexpr double kClosure = 1e-12;
// The wall balance to 1e-9 N: far below any force of interest, far above rounding of K Xw.
inline constexpr double kWallResidualTol_N = 1e-9;
inline constexpr int kWallMaxIterations = 200;
// The first Newton slope by a forward difference of this fraction of the distance to the
// nearer singular end.
inline constexpr double kWallSlopeStep = 1e-7;
// A bracket narrower than this many ulp holds nothing representable but its ends.
inline constexpr double kWallBracketUlps = 4.0;
// A root within this fraction of the range from its far end is the end itself: no root.
inline constexpr double kWallFarEndFraction = 1e-9;
// BDF2 wall rates only up to this step ratio (zero-stability is lost beyond 1 + sqrt 2).
inline constexpr double kBdf2MaxRatio = 2.0;

// --- Friction (support.cpp) ---
// The 2x2 slip mobility is solved as a whole unless it is this near singular (relative to its
// diagonal), when each direction is held on its own.
inline constexpr double kSingularMobility = 1e-12;

// --- Time loops (integrate.hpp) ---
// The tightest relative tolerance the adaptive scheme accepts. Below it some runs' step counts
// grow as 1/rtol (a first-order error source, docs/ACCURACY.md "The tightest tolerance"); the
// wall rates' rounding that first set the floor is gone (Support::film_balance's increments).
inline constexpr double kMinRtol = 1e-10;
// The end of an interval is reached when within this relative distance (rounding of t).
inline constexpr double kEndTimeRelTol = 1e-12;
// The shortest free step: a millionth of the event tolerance, or 64 ulp of t, the larger.
inline constexpr double kShortestStepOfEventTol = 1e-6;
inline constexpr double kShortestStepUlps = 64;
// A step whose evaluation failed (no wall balance, non-finite state) is retried at a quarter:
// the failure says nothing about the error, so the controller has no estimate to go by.
inline constexpr double kFailedStepShrink = 0.25;
// RK4's stability interval on the negative real axis ends at -2.785 (on the imaginary at
// 2.83): a fixed step whose h times the stages' stiffest rate exceeds this grows errors.
inline constexpr double kRk4StabilityLimit = 2.785;
// start_trajectory evaluates the start twice.
inline constexpr std::int64_t kStartEvaluations = 2;

// --- Random forces (random_force.cpp) ---
// Samples per cycle of a random force's highest frequency. The Catmull-Rom interpolant between
// them passes 99.94 % of the power at that frequency (its gain is 0.9997 at 1/16 of the
// sampling rate) and the Nyquist frequency is 8x above the band, so the band is the table's.
inline constexpr double kRandomSamplesPerCycle = 16;
// The longest realisation (samples): 256 MiB of doubles, 512 MiB for the complex FFT buffer
// while it is made. 200 s of a 500 Hz band needs 1.6 million.
inline constexpr std::int64_t kMaxRandomSamples = std::int64_t{1} << 25;

// --- Stepped sine (frequency_response.cpp) ---
// Steps per cycle round up unless the period is within this fraction of a whole number of dt.
inline constexpr double kStepsPerCycleSlack = 1e-9;
// A sampled peak is refined by the parabola through three samples only where both steps are at
// least this long. Closer samples resolve a smooth peak already (the vertex would lift it by
// |f''| h^2 / 8: under 1e-6 N for a 2 kN impact of 0.1 ms at 1 ns), and a vertex through them
// measures the sampled force's own noise (wall rates differenced over picoseconds) instead.
inline constexpr double kMinPeakRefineStep_s = 1e-9;
// How near 2 Cr a film gap counts as the shifted hole's end (eq. 9 has no root beyond it) when
// an adaptive run stops at its step limit: there the deflected wall, recovering at the tube's
// pace under the suction cap, can hold the gap just short of 2 Cr while the steps shrink to the
// event tolerance, and the physical cause, not the step limit, is the run's failure reason
// (docs/STABILITY.md, "A wall left behind").
inline constexpr double kShiftedHoleEndRel = 1e-4;
// A step that turns the support's normal past 90 degrees passes the hole's centre; it misses
// the centre (a pass whose fixed-step result depends on the step, docs/ACCURACY.md) when the
// line of its motion clears the centre by more than this fraction of the step's travel: any
// miss, however small, is resolved by short enough steps (the adaptive scheme's), and only a
// diametral orbit, which clears it by rounding at most, flips at every step.
inline constexpr double kCentrePassMissFraction = 1e-12;
// Frequencies this close (Hz) are the same grid point.
inline constexpr double kSameFrequency_Hz = 1e-12;
// Frequencies a refinement level of the stepped sine can add: the intervals next to the peak
// (two when it sits on a grid point) and one or two at each half-power crossing.
inline constexpr int kMaxRefinedPerLevel = 6;

// --- Natural modes of the finite-element tube (beam_fe.cpp) ---
// Above this many kept DOF (about 100 elements) the lowest modes come from shift-invert Lanczos
// on the sparse matrices: the dense solver's time grows as n^3 and its memory as n^2, the sparse
// one's about linearly (docs/PERFORMANCE.md has both solvers against elements).
inline constexpr int kSparseModesAbove = 600;
// The Lanczos shift, rad^2/s^2: just below zero, -(2 pi 0.1 Hz)^2, so that K - sigma M
// factorises for a tube free to move as a rigid body and sits far below any tube's first mode.
inline constexpr double kModesShift_rad2_per_s2 = -0.394784176;
// Eigenvalues this close (relative) are one multiple eigenvalue (a bending pair).
inline constexpr double kSameModeFrequency = 1e-8;
// Lanczos restarts and relative tolerance on the eigenvalues.
inline constexpr int kModesMaxRestarts = 1000;
inline constexpr double kModesTolerance = 1e-12;

// --- Fluidelastic screen (fluidelastic_stability.cpp, fe_tube_model.cpp) ---
// A curved tube's supports are pinned for the screen by springs along their frames of this many
// times the stiffest element's bending stiffness 12 EI / h^3: the pinned node then moves 1e-6
// of what the span around it does, far below the screen's other approximations.
inline constexpr double kPinStiffnessFactor = 1e6;

}  // namespace hxtube::numerics
