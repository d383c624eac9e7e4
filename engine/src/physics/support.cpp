#include "hxtube/physics/support.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

#include "hxtube/core/invariant.hpp"
#include "hxtube/core/numerics.hpp"
#include "hxtube/physics/contact.hpp"
#include "hxtube/physics/support_geometry.hpp"

namespace hxtube {

// The wall balance's inner steps, run every Newton iteration: inlined, as calls they cost an
// evaluation a tenth of its time (docs/PERFORMANCE.md, "The kernel").
#define HXTUBE_HOT_INLINE [[gnu::always_inline]] inline

Support::Support(const SupportParams& s, const FluidParams& f, const FilmParams& film,
                 InertiaScheme scheme, SupportSkips skips, WallRate wall_rate)
    // Only a wet support type has a film (support_types()).
    : s_(s), fluid_(s.wet ? f : FluidParams{0.0, 0.0}),
      film_(film), geom_{s.R(), s.clearance_m, s.L()}, scheme_(scheme),
      film_scale_(film.model == FilmModel::short_length_modified
                      ? fmod_factor(s.length_over_diameter, film.fmod)
                      : 1.0),
      hs_(s.hs()), hr_(s.hr()), max_suction_(s.max_suction_N()),
      has_film_(fluid_.density_kg_per_m3 > 0 || fluid_.viscosity_Pa_s > 0),
      solve_wall_(has_film_ || !skips.dry_wall_balance), wall_rate_(wall_rate),
      bar_normal_(bar_normal(s)) {
    HXTUBE_INVARIANT(!s.wet || s.geometry == SupportGeometry::circular, "only a drilled hole holds the squeeze film");
    newton_.residual_tol = numerics::kWallResidualTol_N;
    newton_.max_iterations = numerics::kWallMaxIterations;
}

FilmForce Support::film(double e, double vn, double vt) const {
    FilmForce F = short_film(geom_, fluid_, e, vn, vt, film_.inertia, film_.convective_inertia);
    F.Fn0 *= film_scale_; F.Ft0 *= film_scale_; F.Mn *= film_scale_; F.Mt *= film_scale_;
    return F;
}

namespace {

// The friction w that stops the contact point, A + B w = 0. A direction in which the tube
// cannot move (no mobility: the 2-DOF tube's axis, a held DOF) needs none.
Eigen::Vector2d holding_force(const Eigen::Matrix2d& B, const Eigen::Vector2d& A) {
    const bool circ = B(0, 0) > 0, axial = B(1, 1) > 0;
    if (circ && axial && B.determinant() > numerics::kSingularMobility * B(0, 0) * B(1, 1)) return -(B.inverse() * A);
    Eigen::Vector2d w = Eigen::Vector2d::Zero();
    if (circ) w[0] = -A[0] / B(0, 0);
    if (axial) w[1] = -A[1] / B(1, 1);
    return w;
}

}  // namespace

Support::Friction Support::friction(const Eigen::Vector2d& n, const Eigen::Vector2d& t,
                                    const Eigen::Vector2d& slip, const TubeResponse& r,
                                    const FilmForce& F, double Fn, double alt, double mu_k,
                                    double blend) const {
    // Generalised coordinates (y, z | x, rx, ry, rz) of the support node. Friction acts at the
    // contact point, r n from the axis: per newton along t it pushes the centre along t and
    // twists the tube by r about X; per newton along X it pushes the tube axially and bends it
    // by (r nz, -r ny) about (Y, Z). The slip velocity is G^T u'.
    using Vec6 = Eigen::Matrix<double, 6, 1>;
    Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
    Vec6 a0 = Vec6::Zero();
    C.topLeftCorner<2, 2>() = r.mobility;
    a0.head<2>() = r.a_free;
    if (r.extra) {
        C.topRightCorner<2, 4>() = r.extra->cross;
        C.bottomLeftCorner<4, 2>() = r.extra->cross.transpose();
        C.bottomRightCorner<4, 4>() = r.extra->mobility;
        a0.tail<4>() = r.extra->a_free;
    }
    const double rt = s_.tube_radius();
    Vec6 N, T;
    N << n, 0, 0, 0, 0;
    T << t, 0, 0, 0, 0;
    Eigen::Matrix<double, 6, 2> G;
    G.col(0) << t, 0, rt, 0, 0;
    G.col(1) << 0, 0, 1, 0, rt * n.y(), -rt * n.x();
    const Vec6 CN = C * N, CT = C * T;

    // The tangential film force, phi0 + phi w, once the friction w is applied: the exact
    // scheme solves its added mass with the tube's response, the lagged one does not.
    double phi0;
    Eigen::RowVector2d phi = Eigen::RowVector2d::Zero();
    if (scheme_ == InertiaScheme::lagged) {
        phi0 = F.tangential(alt);
    } else {
        const double D = 1.0 + F.Mt * T.dot(CT);
        phi0 = (F.Ft0 - F.Mt * (a0.dot(T) + T.dot(CN) * Fn)) / D;
        phi = -F.Mt / D * (CT.transpose() * G);
    }
    if (blend <= 0) return {phi0, 0.0, Eigen::Vector4d::Zero(), false};
    // Slip acceleration A + B w.
    const Eigen::Matrix<double, 2, 6> GtC = G.transpose() * C;
    const Eigen::Vector2d A = G.transpose() * a0 + GtC * N * Fn + GtC * T * phi0;
    const Eigen::Matrix2d B = GtC * G + (GtC * T) * phi;
    // Friction carries the compressive load only (Fn < 0 pushes the tube off the wall).
    const FrictionForce fr =
        stick_slip_friction(s_.friction, mu_k, std::max(0.0, -Fn), slip, holding_force(B, A) / blend);
    const Eigen::Vector2d w = blend * fr.F;
    return {phi0 + phi.dot(w) + w[0], w[1], G.bottomRows<4>() * w, fr.stick};
}

// The evaluation in named steps: the kinematics at the support, the film's wall balance of
// eq. (9) with its local error, the zone and the forces of the zone, the force law's mode.
Support::Kinematics Support::kinematics(const Eigen::Vector2d& x, const Eigen::Vector2d& v, const TubeResponse& r) const {
    Kinematics k;
    // n: from the support's centre toward the wall the tube is nearer to; e: the distance along it.
    const WallGap g = wall_gap(s_.geometry, bar_normal_, x);
    k.e = g.e;
    k.n = g.n;
    k.t = Eigen::Vector2d(-k.n.y(), k.n.x());
    k.vn = v.dot(k.n);
    k.vt = v.dot(k.t);
    // The surface's velocity at the contact point: circumferential (with the spin about X) and
    // axial (with the rocking about Y and Z).
    k.slip = Eigen::Vector2d(k.vt, 0.0);
    if (r.extra) {
        const Eigen::Vector4d& u = r.extra->v;
        const double rt = s_.tube_radius();
        k.slip += Eigen::Vector2d(rt * u[1], u[0] + rt * (u[2] * k.n.y() - u[3] * k.n.x()));
    }
    return k;
}

Support::FilmContext Support::film_context(const Kinematics& k, const TubeResponse& r, const SupportMemory& mem) const {
    const Eigen::Vector2d &n = k.n, &t = k.t;
    FilmContext c;
    c.e = k.e;
    c.vn = k.vn;
    c.vt = k.vt;
    c.a0n = r.a_free.dot(n);
    c.a0t = r.a_free.dot(t);
    c.Cnn = n.dot(r.mobility * n);
    c.Cnt = n.dot(r.mobility * t);
    c.Ctn = t.dot(r.mobility * n);
    c.Ctt = t.dot(r.mobility * t);
    c.lagged = scheme_ == InertiaScheme::lagged;
    c.aln = mem.a_lag.dot(n);
    c.alt = mem.a_lag.dot(t);
    c.near_share = near_half_share(c.e / s_.clearance_m);
    return c;
}

// The normal force c + k (F0n - Mn (a_n - wall_ddot)), found with the tube's acceleration it
// causes, and its slope in wall_ddot.
HXTUBE_HOT_INLINE std::pair<double, double> Support::film_normal(const FilmContext& m, const FilmForce& F, double c, double k,
                                               double wall_ddot) const {
    if (m.lagged) return std::pair{c + k * F.normal(m.aln - wall_ddot), k * F.Mn};
    // Solve Fn = c + k (F0n - Mn (a_n - wall_ddot)), Ft = F0t - Mt a_t with a = a_free + C F.
    const double Mn = k * F.Mn;
    const double a11 = 1.0 + Mn * m.Cnn, a12 = Mn * m.Cnt;
    const double a21 = F.Mt * m.Ctn, a22 = 1.0 + F.Mt * m.Ctt;
    const double b1 = c + k * F.Fn0 - Mn * (m.a0n - wall_ddot), b2 = F.Ft0 - F.Mt * m.a0t;
    const double det = a11 * a22 - a12 * a21;
    return std::pair{(b1 * a22 - a12 * b2) / det, Mn * a22 / det};
}

// eq. (15) on the film's two halves: the one in suction (the near half when the film pulls the
// tube toward the wall, the far half when it pushes) holds at most Fmax, the one in pressure is
// not capped; the tube feels both, the near wall, whose deflection eq. (9) balances, only the
// near half. Against the wall (share 1) this is the paper's cap and balance on the whole force;
// at the centre (1/2) both halves are alike, so that a crossing's flip keeps the force on the
// tube and the wall's balance (docs/CONTACT.md, "the film's two halves"). The share is the tube
// centre's, fixed during the Newton iteration: from the effective centre e - Xw it would move
// with the trial deflection, and in a violent motion that deflects the wall past the centre the
// residual's kink there would pass for a root.
HXTUBE_HOT_INLINE Support::FilmTrial Support::film_trial(const FilmContext& c, double Xw, double Xw_dot, double Xw_ddot) const {
    const double ee = c.e - Xw;
    const FilmForce F = film(ee, c.vn - Xw_dot, c.vt);
    const double near_share = c.near_share;
    auto [Fn, slope] = film_normal(c, F, 0.0, 1.0, Xw_ddot);
    double Fn_wall = near_share * Fn, wall_slope = near_share * slope;
    const bool capped = Fn > 0 ? Fn_wall > max_suction_ : Fn - Fn_wall < -max_suction_;
    if (capped && Fn > 0) {
        // The cap alone holds the near wall, a massless spring then, whose acceleration
        // is no longer the film's: the far half's inertia is the tube's against the hole.
        Fn = film_normal(c, F, max_suction_, 1.0 - near_share, 0.0).first;
        Fn_wall = max_suction_;  // flat in Xw'': wall_slope stays the uncapped law's
    } else if (capped) {
        std::tie(Fn, slope) = film_normal(c, F, -max_suction_, near_share, Xw_ddot);
        Fn_wall = Fn + max_suction_;
        wall_slope = slope;
    }
    const double Ft = c.lagged ? F.tangential(c.alt) : (F.Ft0 - F.Mt * (c.a0t + c.Ctn * Fn)) / (1.0 + F.Mt * c.Ctt);
    return {Fn, Fn_wall, Ft, Xw_dot, Xw_ddot, wall_slope, capped};
}

// A trial deflection, its rates by backward differences from the accepted memory (the paper's
// section 4.1; an IMEX stage's memory is its stage base and h its gamma h), or BDF2. The unknown
// is the trial's departure q from the memory's linear predictor X0 + h X0': the rates come from q
// without cancellation (X'' = q / h^2 for backward differences), where differencing the
// deflection itself leaves X'' no finer than X's last bit over h^2: times the film's added mass,
// a force noise that grows as the step shrinks, which no tolerance could get below.
HXTUBE_HOT_INLINE Support::FilmTrial Support::predicted_trial(const FilmContext& c, const WallStep& w, double q) const {
    const SupportMemory& mem = w.mem;
    const double h = w.h;
    const double Xw = w.predicted + q;
    if (w.bdf2) {
        // BDF2 on the wall's deflection and on its rate, as a first-order system (X, X'):
        // the slope at the end of the quadratic through the last two accepted values and
        // this one, for each, written in increments from the last (c0 + c1 + c2 = 0).
        const double r = w.ratio, c0 = (1 + 2 * r) / (1 + r), c2 = r * r / (1 + r);
        const double dV = r / (1 + r) * mem.Xw_film_dot + (c0 * q + c2 * (mem.Xw_film_before - mem.Xw_film)) / h;
        return film_trial(c, Xw, mem.Xw_film_dot + dV, (c0 * dV + c2 * (mem.Xw_film_dot_before - mem.Xw_film_dot)) / h);
    }
    if (!(h > 0)) return film_trial(c, Xw, mem.Xw_film_dot, 0.0);
    return film_trial(c, Xw, mem.Xw_film_dot + q / h, q / (h * h));
}

// The wall as the IMEX scheme integrated it, with the acceleration that balances it there, so
// that the wall's balance holds: the near half's load is piecewise affine and increasing in it
// (Newton ends on the piece that holds the root, at most one kink per half away). Where the
// suction cap holds the load below what the wall asks, no acceleration balances it: the given
// one, or the least change from it that reaches the cap (the far half's inertia on the tube then
// follows that acceleration).
void Support::given_wall_balance(FilmBalance& out, const FilmContext& c, const SupportMemory& mem) const {
    const double X = mem.Xw_film, V = mem.Xw_film_dot, balanced = -wall_force(X, V);
    auto held = [&](const FilmTrial& t) { return t.capped && t.Fn_wall == max_suction_ && balanced >= max_suction_; };
    out.solve.Xw = X;
    double ddot = mem.given_ddot;
    out.forces = film_trial(c, X, V, ddot);
    for (int i = 0; i < 4 && out.forces.wall_mass > 0 && !held(out.forces); ++i) {
        const double gap = balanced - out.forces.Fn_wall;
        if (std::abs(gap) <= numerics::kWallResidualTol_N) break;
        const double to_cap = (max_suction_ - out.forces.Fn_wall) / out.forces.wall_mass;
        const bool reaches_cap = !out.forces.capped && balanced >= max_suction_ && gap / out.forces.wall_mass >= to_cap;
        ddot += reaches_cap ? to_cap : gap / out.forces.wall_mass;
        out.forces = film_trial(c, X, V, ddot);
        if (reaches_cap) break;
    }
}

// eq. (9) solved by Newton for the departure from the predictor, within the hole.
void Support::newton_wall_balance(FilmBalance& out, const FilmContext& c, const WallStep& w) const {
    FilmTrial last{};
    double last_q = std::numeric_limits<double>::quiet_NaN();
    auto residual = [&](double q) {
        last = predicted_trial(c, w, q);
        last_q = q;
        return wall_force(w.predicted + q, last.Xw_dot) + last.Fn_wall;
    };
    const double e = c.e, Cr = s_.clearance_m;
    const double lo = e - Cr * (1.0 - numerics::kClosure), hi = e + Cr * (1.0 - numerics::kClosure);
    // From an earlier stage's acceleration, the predictor, or with the effective centre at the
    // hole centre.
    double guess = w.predicted > lo && w.predicted < hi ? 0.0 : e - w.predicted;
    if (w.mem.hinted && !w.bdf2 && w.h > 0) {
        const double q = w.h * w.h * w.mem.hint_ddot;
        if (w.predicted + q > lo && w.predicted + q < hi) guess = q;
    }
    out.solve = solve_wall_deflection(residual, guess, lo - w.predicted, hi - w.predicted, newton_,
                                      w.mem.hinted ? w.mem.hint_slope : 0.0);
    out.forces = last_q == out.solve.Xw ? last : predicted_trial(c, w, out.solve.Xw);
    out.solve.Xw += w.predicted;
}

Support::FilmBalance Support::film_balance(const Kinematics& k, const TubeResponse& r, const SupportMemory& mem,
                                           double h) const {
    const FilmContext c = film_context(k, r, mem);
    const double ratio = mem.step_before > 0 ? h / mem.step_before : 0.0;
    const bool bdf2 = wall_rate_ == WallRate::bdf2 && h > 0 && ratio > 0 && ratio <= numerics::kBdf2MaxRatio;
    FilmBalance out;
    out.bdf2 = bdf2;
    // Without a film nothing deflects the wall: the balance K Xw (1 + 1.5 beta Xw') = 0 has the
    // root Xw = 0, which the iteration would find to 1e-9 N / K.
    out.solve = WallSolve{0.0, 0, true};
    out.forces = FilmTrial{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, false};
    if (!solve_wall_) return out;
    if (mem.wall_given) {
        given_wall_balance(out, c, mem);
        return out;
    }
    newton_wall_balance(out, c, WallStep{mem, h, ratio, mem.Xw_film + mem.Xw_film_dot * h, bdf2});
    if (h > 0) out.local_error = wall_local_error(out.solve.Xw, mem, h, bdf2);
    return out;
}

// Milne's device: the corrector against the explicit predictor of the same order, from the
// memory. Backward Euler: X - (X0 + h X0') = h^2 X'', twice its error. BDF2: against the
// quadratic through X0, X0' and X(-h_before), X - P = h^3 X'''/9 at a constant step, half its
// error of 2/9 h^3 X'''.
double Support::wall_local_error(double Xw, const SupportMemory& mem, double h, bool bdf2) {
    double predicted = mem.Xw_film + h * mem.Xw_film_dot, factor = 0.5;
    if (bdf2) {
        const double hb = mem.step_before;
        const double c = (mem.Xw_film_before - mem.Xw_film + mem.Xw_film_dot * hb) / (hb * hb);
        predicted += c * h * h;
        factor = 2.0;
    }
    return factor * std::abs(Xw - predicted);
}

// The asperities engage when they would push the wall further than the film does, i.e. when
// the film balance's thickness hx falls to hr + hs; contact ends when the film again holds the
// wall clear. At either crossing both deflections are equal, so K Xw is continuous.
void Support::zone_forces(SupportEval& out, const Kinematics& k, const FilmBalance& fb, const TubeResponse& r,
                          const SupportMemory& mem, bool unloaded) const {
    const double Cr = s_.clearance_m, K = s_.K_N_per_m, beta = s_.beta_s_per_m;
    const double Xw_contact = contact_deflection(k);
    if (unloaded || Xw_contact < fb.solve.Xw) {
        out.zone = Zone::fluid;
        out.Xw = fb.solve.Xw; out.Xw_dot = fb.forces.Xw_dot;
        out.Fn = fb.forces.Fn; out.Ft = fb.forces.Ft;
        out.Fn_wall = fb.forces.Fn_wall;
        out.capped = fb.forces.capped;
        out.mu_k = mem.mu_k;
        return;
    }
    const double gap = s_.contact_zone_gap == ContactZoneGap::film ? out.hx : Cr - k.e;
    out.zone = gap <= hs_ ? Zone::full_contact : Zone::transition;
    out.Xw = Xw_contact; out.Xw_dot = k.vn;
    // Hunt-Crossley turns tensile when the tube leaves faster than 1 / (1.5 beta); asperities
    // cannot pull, and what holds the tube to the wall then is the film's suction, capped by
    // cavitation (eq. 15) in this zone as in the film's, whose near half (share 1 against the
    // wall) carries it.
    out.Fn = out.Fn_contact = out.Fn_wall = std::min(hunt_crossley(K, beta, Xw_contact, k.vn), max_suction_);
    out.capped = out.Fn == max_suction_;
    out.blend = roughness_blend(gap, hs_, hr_);
    out.mu_k = mem.in_contact ? mem.mu_k : impact_angle_friction(s_.friction, k.vn, out.v_slip);
    // With the wall riding on the asperities the film thickness stays hr + hs and its squeeze
    // rate is zero; only the tangential film force remains.
    const bool frozen = s_.contact_tangential_film == ContactTangentialFilm::paper_frozen && out.zone == Zone::full_contact;
    const FilmForce F = has_film_ ? film(frozen ? Cr - hs_ : Cr - hr_ - hs_, 0.0, k.vt) : FilmForce{};
    const Friction fr = friction(k.n, k.t, k.slip, r, F, out.Fn, mem.a_lag.dot(k.t), out.mu_k, out.blend);
    out.Ft = fr.Ft; out.Fa = fr.Fa; out.F_extra = fr.F_extra; out.stick = fr.stick;
}

// Where the force law switches (Support::mode).
unsigned Support::mode_of(const SupportEval& out) const {
    const bool contact = out.zone != Zone::fluid;
    const bool band = contact && out.v_slip < s_.friction.stick_velocity_m_per_s;
    const bool compressive = contact && out.Fn_contact < 0;
    return (contact ? 1u : 0u) | (band ? 2u : 0u) | (out.capped ? 4u : 0u) | (compressive ? 8u : 0u);
}

SupportEval Support::evaluate(const Eigen::Vector2d& x, const Eigen::Vector2d& v,
                              const TubeResponse& r, const SupportMemory& mem, double h) const {
    const Kinematics k = kinematics(x, v, r);
    // A normal that turns by less than 90 degrees a step carries the memory along: the wall
    // deflection follows the nearest point. One that turns further has passed the centre, where
    // the film's pressure is antisymmetric and deflects the far wall as much the other way: a
    // straight crossing flips the memory, so that the deflection vector, the effective centre
    // and the film force stay continuous however the crossing falls between steps; in between,
    // the factor is linear in the cosine, continuous in the state (docs/MODEL.md, "the wall
    // memory at a centre crossing"). A pass off the centre that the steps resolve turns the
    // normal gradually and carries the deflection round instead: the two part when the wall is
    // deflected far (docs/ACCURACY.md).
    SupportMemory wall = mem;
    const double carry = std::min(1.0, 1.0 + 2.0 * mem.n.dot(k.n));
    if (carry < 1.0) {
        wall.Xw_film *= carry; wall.Xw_film_dot *= carry;
        wall.Xw_film_before *= carry; wall.Xw_film_dot_before *= carry;
    }
    // Under the `unloaded` exit asperities that would not press carry no contact: the film
    // holds the tube, and where a contact ends it takes over from the wall where the contact
    // left it, moving with the tube (zero squeeze rate).
    const bool unloaded = s_.contact_exit == ContactExit::unloaded &&
                          hunt_crossley(s_.K_N_per_m, s_.beta_s_per_m, contact_deflection(k), k.vn) >= 0;
    if (unloaded && mem.in_contact) {
        wall.Xw_film = mem.Xw;
        wall.Xw_film_dot = mem.Xw_dot;
        wall.step_before = 0.0;
    }
    // An IMEX stage's increments, along the memory's normal like the rest.
    wall.Xw_film += carry * mem.stage_dX;
    wall.Xw_film_dot += carry * mem.stage_dV;
    wall.given_ddot = carry * mem.given_ddot;
    wall.hint_ddot = carry * mem.hint_ddot;
    const FilmBalance fb = film_balance(k, r, wall, h);
    SupportEval out;
    out.newton_iterations = fb.solve.iterations;
    out.wall_slope = std::isfinite(fb.solve.slope) ? fb.solve.slope : 0.0;
    out.status = fb.solve.converged ? StepStatus::ok
                 : fb.solve.no_root     ? StepStatus::wall_left_behind
                                        : StepStatus::wall_newton_failed;
    out.e = k.e; out.vn = k.vn; out.vt = k.vt;
    out.n = k.n;
    out.v_slip = k.slip.norm();
    out.Xw_film = fb.solve.Xw; out.Xw_film_dot = fb.forces.Xw_dot; out.Xw_film_ddot = fb.forces.Xw_ddot;
    out.carry = carry;
    out.memory_Xw_film = wall.Xw_film; out.memory_age = h;
    out.memory_Xw_film_dot = wall.Xw_film_dot;
    out.Xw_film_error = fb.local_error;
    out.film_capped = fb.forces.capped;
    out.hx = s_.clearance_m - k.e + fb.solve.Xw;
    out.at_shifted_hole_end = out.hx >= 2 * s_.clearance_m * (1 - numerics::kShiftedHoleEndRel);
    zone_forces(out, k, fb, r, mem, unloaded);
    out.F = out.Fn * k.n + out.Ft * k.t;
    out.mode = mode_of(out);
    return out;
}

SupportMemory Support::commit(const SupportEval& ev, const Eigen::Vector2d& a) {
    SupportMemory m;
    m.Xw_film = ev.Xw_film;
    m.Xw_film_dot = ev.Xw_film_dot;
    m.Xw_film_before = ev.memory_Xw_film;
    m.step_before = ev.memory_age;
    m.Xw_film_dot_before = ev.memory_Xw_film_dot;
    m.in_contact = ev.zone != Zone::fluid;
    m.Xw = ev.Xw;
    m.Xw_dot = ev.Xw_dot;
    m.mu_k = ev.mu_k;
    m.n = ev.n;
    m.a_lag = a;
    return m;
}

}  // namespace hxtube
