// Periodic orbits of the 2-DOF tube under a harmonic force, by shooting: the period map
// x(0) -> x(T) on fixed steps, its Jacobian (the monodromy matrix, whose eigenvalues are the
// Floquet multipliers) from finite differences of whole periods, and Newton on x(T) = x(0).
//
// The map's state is the tube's (y, z, vy, vz) plus the support memory accepted one step
// before the period starts (the wall deflection and rates the backward differences use): a
// period starts by evaluating x0 against that memory over one step, as the step that ends the
// previous period does, so that a converged orbit continues into itself. The memory is carried
// from period to period rather than differentiated: the wall follows the film within a step or
// two, so its own multipliers are near zero and the tube's four are the orbit's stability.
//
// Half-period symmetry: with a centrally symmetric support and the one harmonic as the only
// force, the system is unchanged by x -> -x together with t -> t + T/2 (the force changes sign
// over half a period, and every force law of the support is odd). Its symmetric orbits, x(t +
// T/2) = -x(t), are the fixed points of the half-period map P(x) = -x(T/2), at half the cost
// of each iterate and each differenced column; the orbit's monodromy matrix is DP^2 (its
// multipliers the squares of DP's eigenvalues). A real eigenvalue of DP below -1 is where the
// symmetric orbit turns unstable to a pair of asymmetric ones (a pitchfork: the whole period's
// multiplier passes +1 with no fold), which the half map tells from a fold (DP's passes +1).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstdint>

#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

// The map is continuous (the wall memory is carried through the centre, support.cpp) but not
// smooth below ~1e-5 (typical-scale units): the force law switches inside steps (contact, the
// suction cap) and the wall balance is solved to a tolerance. Measured on Fig. 7's branches, a
// difference step of 1e-6 makes a stable orbit's largest multiplier 1.012, of 1e-5 1.007, of
// 1e-4 (the default) 0.986; the Newton tolerance lies above that noise.
struct ShootingOptions {
    double newton_tol = 1e-6;  // on max |x(T) - x(0)| in units of the tube's typical scale
    int max_newton = 12;
    double fd_step = 1e-4;     // finite-difference step, in the same units
    bool half_period_symmetry = true;  // the half-period map where the system allows it
};

// Whether the tube at the stepped harmonic `excitation_index` of `base` has the half-period
// symmetry: a centrally symmetric support, and that harmonic, on for ever, the only force.
bool half_period_symmetric(const RunSpec& base, int excitation_index);

// A point of the map's domain: the tube's state at t = 0 and the memory accepted at t = -dt.
struct OrbitStart {
    Eigen::Vector4d x = Eigen::Vector4d::Zero();
    SupportMemory mem;
};

// The map's image: x(T) and the memory accepted at T - dt (the next period's OrbitStart), or
// for the half-period map -x(T/2) and the reflected memory accepted at T/2 - dt.
struct PeriodResult {
    Eigen::Vector4d x_end = Eigen::Vector4d::Zero();
    SupportMemory mem_before_end;
    double amplitude_m = 0;        // half the peak-to-peak displacement along the excitation
    StepStatus status = StepStatus::ok;
    std::int64_t steps = 0;
};

// One period of the tube at one frequency of the stepped harmonic, in `steps_per_period` RK4
// steps (a count held fixed along a branch, so that the map is smooth in the frequency too;
// rounded up to an even count for the half-period map), or half of it where `half_period` and
// the system has the symmetry.
class PeriodMap {
public:
    PeriodMap(const RunSpec& base, int excitation_index, double frequency_Hz, int steps_per_period, bool half_period);

    PeriodResult operator()(const OrbitStart& s) const;

    double frequency_Hz() const { return f_; }
    // Maps per period: 2 for the half-period map, whose Jacobian squared is the monodromy.
    int maps_per_period() const { return half_ ? 2 : 1; }
    // Where the period starts: the excitation's crest. Near resonance, where a strong response
    // meets the wall, the displacement lags the force by a quarter period, so the tube then
    // crosses the centre, far from either wall, and the wall memory the map carries is the
    // film's small, slowly varying deflection rather than that of an impact or a contact exit.
    double start_time_s() const { return t0_; }
    // Scaled state, u = x / scale: the units of the tolerances and of the continuation.
    const Eigen::Vector4d& scale() const { return scale_; }

private:
    Tube2Dof sys_;
    bool half_;
    int n_;  // steps per period
    double f_, dt_, t0_;
    int dir_;
    Eigen::Vector4d scale_;
};

// The map's Jacobian in scaled units (the monodromy matrix d x(T) / d x(0), or DP for the
// half-period map), by forward differences about `at` (whose image is `nominal`): four
// iterates, four more at 10x the step where the first say unstable.
Eigen::Matrix4d map_jacobian(const PeriodMap& map, const OrbitStart& at, const PeriodResult& nominal,
                             const ShootingOptions& o, std::int64_t& steps);

struct PeriodicOrbit {
    OrbitStart start;
    PeriodResult period;                  // the map's image of `start`
    Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();   // the map's
    Eigen::Matrix4d monodromy = Eigen::Matrix4d::Zero();  // the whole period's
    Eigen::Vector4cd multipliers = Eigen::Vector4cd::Zero();
    double max_multiplier = 0;            // the largest modulus: above 1, unstable
    bool converged = false;
    int iterations = 0;
    double residual = 0;                  // max |x(T) - x(0)| and memory mismatch, scaled units
    std::int64_t steps = 0;
};

// How far two wall memories differ, in the scale's units (deflections in its first entry's,
// rates in its third's). A periodic orbit has x(T) = x(0) and the memory it ends its period
// with the one it started from: a start on another orbit's memory is a kick at t = 0.
double memory_mismatch(const SupportMemory& a, const SupportMemory& b, const Eigen::Vector4d& scale);

// One Newton iterate of a period: x(T) - x(0) in scaled units, the residual (that, or the
// memory's mismatch, whichever is larger) and what the iteration does next. The memory is
// carried, not solved for: an iterate periodic in x but not in the memory runs one more period
// on the memory it ended with.
struct PeriodIterate {
    enum class Next { converged, memory_only, correct };
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    double residual = 0;
    Next next = Next::correct;
};
PeriodIterate period_iterate(const OrbitStart& start, const PeriodResult& period, const Eigen::Vector4d& scale, double tol);

// Broyden's update of a Jacobian J of g after the step du changed g from g_prev to g: the
// secant condition J du = g - g_prev, the least change of J that meets it.
template <class Jacobian, class Step>
void broyden_update(Jacobian& J, const Eigen::Vector4d& g, const Eigen::Vector4d& g_prev, const Step& du) {
    J += (g - g_prev - J * du) * du.transpose() / du.squaredNorm();
}

// The monodromy matrix (the Jacobian to the power maps_per_period), the Floquet multipliers
// and their largest modulus, from the orbit's map Jacobian.
void floquet(PeriodicOrbit& orbit, int maps_per_period);

// Whether a symmetric orbit (the half-period map's fixed point) is unstable to asymmetric ones:
// a real eigenvalue of its Jacobian below -1 by more than the differences resolve.
bool breaks_symmetry(const Eigen::Matrix4d& half_period_jacobian);

// A multiplier modulus above 1 by more than the finite differences resolve is unstable.
bool is_stable(double max_multiplier);

// Newton on x(T) = x(0) at the map's frequency from `guess` (Broyden updates of the Jacobian
// between fresh ones), then the monodromy and multipliers of the orbit found.
PeriodicOrbit find_periodic_orbit(const PeriodMap& map, OrbitStart guess, const ShootingOptions& o);

}  // namespace hxtube
