// One loose circular support: the three zones of Section 3.3, the wall deflection balance eq. (9),
// the suction limit eq. (15), contact and friction. This is the force part of the "system".
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>

#include "hxtube/core/parameters.hpp"
#include "hxtube/core/step_status.hpp"
#include "hxtube/physics/squeeze_film.hpp"
#include "hxtube/physics/wall_deflection.hpp"

namespace hxtube {

enum class Zone : int { fluid = 0, transition = 1, full_contact = 2 };

// The most loose supports one tube model holds (their modes share a 32-bit word).
inline constexpr int kMaxSupports = 8;

// The support node's other degrees of freedom, in the order x, rx, ry, rz: what friction at the
// contact point needs from a tube that has them (6-DOF, finite elements). Generalised forces
// on them are (Fx, Mx, My, Mz).
struct NodeExtraDofs {
    Eigen::Vector4d v = Eigen::Vector4d::Zero();       // vx (m/s), wx, wy, wz (rad/s)
    Eigen::Vector4d a_free = Eigen::Vector4d::Zero();  // their accelerations without the support
    Eigen::Matrix4d mobility = Eigen::Matrix4d::Zero();          // their response to (Fx, Mx, My, Mz)
    Eigen::Matrix<double, 2, 4> cross = Eigen::Matrix<double, 2, 4>::Zero();  // (y, z) response to them
};

// How the tube's acceleration at the support responds to the support force: a = a_free + C F.
// For the 2-DOF tube C = I/m; for a modal model C sums the support node's mode shapes. `extra`
// is null for a tube that only moves in Y and Z: friction then acts at the tube's centre.
struct TubeResponse {
    Eigen::Vector2d a_free = Eigen::Vector2d::Zero();
    Eigen::Matrix2d mobility = Eigen::Matrix2d::Zero();
    const NodeExtraDofs* extra = nullptr;
};

// Work the support can leave out without changing its result (each measured by
// `hxtube bench skips`, docs/PERFORMANCE.md); off only to measure them.
struct SupportSkips {
    bool dry_wall_balance = true;   // no film: Xw = 0 without a Newton iteration
};

// How the wall's rates in the film balance eq. (9) are taken from the accepted deflections:
// backward differences over the time since the last one (the paper's section 4.1; first
// order), or the variable-step BDF2 formula on the deflection and on its rate (second order,
// A-stable, for the adaptive scheme), falling back to the first where there is no earlier
// point or the step ratio exceeds numerics::kBdf2MaxRatio.
enum class WallRate { backward_difference, bdf2 };

// The fluid inertia either enters exactly (solved with the tube's response) or, as in the
// paper's eq. (20), from the previous step's acceleration.
enum class InertiaScheme { exact_added_mass, lagged };

// What the support remembers between accepted steps.
struct SupportMemory {
    // The film-balance deflection (eq. 9) and its rate at the last accepted step. It is carried
    // on through contact, as the deflection the film alone would cause, so that its film
    // thickness hx tells how deep the asperities are loaded and when contact ends.
    double Xw_film = 0, Xw_film_dot = 0;
    // The deflection and rate accepted before those, and the step between them (0: none), for
    // the second-order wall rates.
    double Xw_film_before = 0, Xw_film_dot_before = 0, step_before = 0;
    bool in_contact = false;
    double Xw = 0, Xw_dot = 0;  // the wall itself (the contact's, eq. 14, in contact)
    double mu_k = 0;            // kinetic friction of the current contact, fixed at its onset
    // The normal the deflection was found along (zero before the first step): a step that
    // reverses it has crossed the centre, and the deflection remembered is the far wall's.
    Eigen::Vector2d n = Eigen::Vector2d::Zero();
    Eigen::Vector2d a_lag = Eigen::Vector2d::Zero();  // accepted acceleration (lagged scheme)
    // A stage of the IMEX scheme (ArkImex), which integrates the wall: the increments of the
    // deflection and its rate over the step so far, added to those above (along this memory's
    // normal). With `wall_given` the wall is the step's result, its acceleration `given_ddot`,
    // and no balance is solved. Zero and false for every other scheme.
    double stage_dX = 0, stage_dV = 0, given_ddot = 0;
    bool wall_given = false;
    // An earlier stage's solve of the same step, where the balance is solved (ArkImex): its
    // acceleration X'', from which this stage's start is guessed (the departure q = h^2 X''),
    // and its slope dR/dq (0: none), the same at every stage's gamma h. They speed the Newton
    // iteration up; its root, to its tolerance, is the same.
    double hint_ddot = 0, hint_slope = 0;
    bool hinted = false;

    // The same acceleration with an undeformed wall and no contact (a start).
    SupportMemory undeformed() const {
        SupportMemory m;
        m.a_lag = a_lag;
        return m;
    }
    // The memory of the state reflected through the centre (x -> -x): the deflections and
    // rates are along the normal, which turns over with the state, as do the vectors.
    SupportMemory reflected() const {
        SupportMemory m = *this;
        m.n = -n;
        m.a_lag = -a_lag;
        return m;
    }
};

struct SupportEval {
    Eigen::Vector2d F = Eigen::Vector2d::Zero();  // force on the tube, global (y, z), N
    double Fn = 0, Ft = 0;      // along n (outward; > 0 is suction) and t, N
    double Fn_contact = 0;      // solid part of the normal force, N
    double Fn_wall = 0;         // the part of Fn on the near wall, which eq. (9) balances, N
    double Fa = 0;              // axial friction force, N (tubes with an x DOF)
    Eigen::Vector4d F_extra = Eigen::Vector4d::Zero();  // (Fx N, Mx, My, Mz N m) on the extra DOF
    double v_slip = 0;          // speed of the tube's surface over the support at the contact, m/s
    double Xw = 0, Xw_dot = 0;  // wall deflection, m, and rate, m/s
    double Xw_film = 0, Xw_film_dot = 0;  // eq. (9) deflection and rate
    double Xw_film_ddot = 0;              // and its acceleration (the film inertia's)
    // What the memory's wall was multiplied by to follow the normal: 1 along the same normal,
    // -1 for a straight crossing of the centre (Support::evaluate).
    double carry = 1;
    // The memory it was found from, and h (what the next memory keeps as "before").
    double memory_Xw_film = 0, memory_Xw_film_dot = 0, memory_age = 0;
    // Local error of Xw_film over the step from the memory, m: the wall rates integrate the
    // deflection (backward Euler or BDF2), outside the tube state a Runge-Kutta error estimate
    // sees; 0 when the memory is not from an earlier time.
    double Xw_film_error = 0;
    double hx = 0;              // film thickness of the eq. (9) balance, Cr - e + Xw_film, m
    // hx within numerics::kShiftedHoleEndRel of 2 Cr: the wall left behind at the end of eq.
    // (9)'s shifted hole, where the balance has no root beyond (docs/STABILITY.md).
    bool at_shifted_hole_end = false;
    double e = 0, vn = 0, vt = 0;  // radial displacement and velocities of the tube centre
    Eigen::Vector2d n = Eigen::Vector2d::Zero();  // unit normal toward the nearer wall
    double blend = 0;           // p of eq. (12)
    double mu_k = 0;
    Zone zone = Zone::fluid;
    unsigned mode = 0;          // the force law in force (Support::mode)
    bool capped = false;        // the suction cap holds (eq. 15)
    // The suction cap holds on the eq. (9) balance (in contact, the balance carried through
    // it, whose wall ArkImex integrates; there `capped` is the contact's).
    bool film_capped = false;
    bool stick = false;
    int newton_iterations = 0;
    double wall_slope = 0;      // the balance's last slope dR/dq (0: no Newton iteration), N/m
    // Not ok: the wall balance failed (shrink the step), or has no root (wall_left_behind).
    StepStatus status = StepStatus::ok;
};

class Support {
public:
    Support(const SupportParams& s, const FluidParams& f, const FilmParams& film,
            InertiaScheme scheme, SupportSkips skips = {}, WallRate wall_rate = WallRate::backward_difference);

    // h > 0: time since `mem` was accepted (h = 0 holds the wall rate at mem.Xw_film_dot).
    SupportEval evaluate(const Eigen::Vector2d& x, const Eigen::Vector2d& v, const TubeResponse& r,
                         const SupportMemory& mem, double h) const;

    // Memory after accepting `ev`; `a` is the tube's accepted acceleration at the support.
    static SupportMemory commit(const SupportEval& ev, const Eigen::Vector2d& a);

    const SupportParams& params() const { return s_; }

    // The wall's local error relative to the clearance (the adaptive scheme's error norm).
    double wall_error(const SupportEval& ev) const { return ev.Xw_film_error / s_.clearance_m; }

    // Where the force law switches (its value or slope jumps), as a number that changes there:
    // contact on or off, the contact point inside or outside the sticking band, the suction
    // cap on or off; and where the solid force changes sign, which is where the metrics' contact
    // (a compressive solid force) and its wear begin and end. An event-locating integrator
    // steps onto these changes. evaluate() records it in SupportEval::mode, in kModeBits bits.
    static constexpr int kModeBits = 4;
    unsigned mode(const SupportEval& ev) const { return ev.mode; }

private:
    // The tube's motion at the support: normal n (toward the nearer wall), tangent t, distance e
    // along n, normal and tangential speeds, and the slip velocity at the contact point
    // (circumferential, axial).
    struct Kinematics {
        Eigen::Vector2d n, t, slip;
        double e = 0, vn = 0, vt = 0;
    };
    // Fn: the film's force on the tube; Fn_wall: its near half's, which eq. (9) balances;
    // wall_mass: that one's slope in the wall's acceleration (the added mass the wall moves;
    // where the suction cap holds the load flat, the uncapped law's, so that a Newton step on
    // the acceleration can leave the cap); capped: eq. (15).
    struct FilmTrial { double Fn, Fn_wall, Ft, Xw_dot, Xw_ddot, wall_mass; bool capped; };
    // The film's wall balance of eq. (9): the deflection found, the film forces there, and the
    // deflection's local error over the step.
    struct FilmBalance {
        WallSolve solve;
        FilmTrial forces;
        double local_error = 0;
        bool bdf2 = false;
    };
    // What a trial's film forces depend on besides the wall: the tube's motion at the support,
    // its free acceleration and mobility there (or the lagged acceleration), the near half's share.
    struct FilmContext {
        double e, vn, vt, a0n, a0t, Cnn, Cnt, Ctn, Ctt, aln, alt, near_share;
        bool lagged;
    };
    // The step a trial deflection's rates are taken over: the memory, h, its ratio to the step
    // before, the memory's linear predictor X0 + h X0', and whether the rates are BDF2's.
    struct WallStep {
        const SupportMemory& mem;
        double h, ratio, predicted;
        bool bdf2;
    };
    Kinematics kinematics(const Eigen::Vector2d& x, const Eigen::Vector2d& v, const TubeResponse& r) const;
    FilmBalance film_balance(const Kinematics& k, const TubeResponse& r, const SupportMemory& mem, double h) const;
    FilmContext film_context(const Kinematics& k, const TubeResponse& r, const SupportMemory& mem) const;
    std::pair<double, double> film_normal(const FilmContext& m, const FilmForce& F, double c, double k, double wall_ddot) const;
    // The film forces for a wall deflection, rate and acceleration, under the suction cap.
    FilmTrial film_trial(const FilmContext& c, double Xw, double Xw_dot, double Xw_ddot) const;
    FilmTrial predicted_trial(const FilmContext& c, const WallStep& w, double q) const;
    void given_wall_balance(FilmBalance& out, const FilmContext& c, const SupportMemory& mem) const;
    void newton_wall_balance(FilmBalance& out, const FilmContext& c, const WallStep& w) const;
    // The wall's own force in eq. (9), K Xw (1 + 1.5 beta |Xw| Xw'/Xw), which the film's balances.
    double wall_force(double Xw, double Xw_dot) const {
        const double K = s_.K_N_per_m, beta = s_.beta_s_per_m;
        return K * Xw + 1.5 * beta * K * std::abs(Xw) * Xw_dot;
    }
    static double wall_local_error(double Xw, const SupportMemory& mem, double h, bool bdf2);
    // The zone (fluid, transition, full contact) and its normal, tangential and friction forces.
    // `unloaded`: the asperities would not press, so there is no contact whatever the film
    // balance says (ContactExit::unloaded).
    void zone_forces(SupportEval& out, const Kinematics& k, const FilmBalance& fb, const TubeResponse& r,
                     const SupportMemory& mem, bool unloaded) const;
    unsigned mode_of(const SupportEval& out) const;
    // eq. (14): the wall's deflection with the tube on the asperities.
    double contact_deflection(const Kinematics& k) const { return k.e - s_.clearance_m + hr_ + hs_; }
    FilmForce film(double e, double vn, double vt) const;
    struct Friction { double Ft, Fa; Eigen::Vector4d F_extra; bool stick; };
    Friction friction(const Eigen::Vector2d& n, const Eigen::Vector2d& t, const Eigen::Vector2d& v,
                      const TubeResponse& r, const FilmForce& F, double Fn, double alt, double mu_k,
                      double blend) const;

    SupportParams s_;
    FluidParams fluid_;
    FilmParams film_;
    FilmGeometry geom_;
    InertiaScheme scheme_;
    double film_scale_, hs_, hr_, max_suction_;
    bool has_film_;             // false: the film force is zero and the wall balance is Xw = 0
    bool solve_wall_;           // run the wall Newton (with a film, or with the skip off)
    WallRate wall_rate_;
    Eigen::Vector2d bar_normal_;
    WallSolverOptions newton_;
};

}  // namespace hxtube
