#include "hxtube/support.hpp"

#include <cmath>
#include <limits>

#include "hxtube/contact.hpp"

namespace hxtube {

namespace {
// The effective eccentricity is kept within 1 - kClosure of the wall: the film force is finite
// there (gamma ~ 1.4e-6) and the residual has long since changed sign.
constexpr double kClosure = 1e-12;
}  // namespace

Support::Support(const SupportParams& s, const FluidParams& f, const FilmParams& film,
                 InertiaScheme scheme)
    : s_(s), fluid_(f), film_(film), geom_{s.R(), s.clearance_m, s.L()}, scheme_(scheme),
      film_scale_(film.model == FilmModel::short_length_modified
                      ? fmod_factor(s.length_over_diameter, film.fmod)
                      : 1.0),
      hs_(s.hs()), hr_(s.hr()), max_suction_(s.max_suction_N()) {
    // The wall balance to 1e-9 N: far below any force of interest, far above rounding of K Xw.
    newton_.residual_tol = 1e-9;
}

FilmForce Support::film(double e, double vn, double vt) const {
    FilmForce F = short_film(geom_, fluid_, e, vn, vt, film_.inertia);
    F.Fn0 *= film_scale_; F.Ft0 *= film_scale_; F.Mn *= film_scale_; F.Mt *= film_scale_;
    return F;
}

SupportEval Support::evaluate(const Eigen::Vector2d& x, const Eigen::Vector2d& v,
                              const TubeResponse& r, const SupportMemory& mem, double h) const {
    SupportEval out;
    const double e = x.norm();
    // At e = 0 the film is isotropic (eq. 18), so any normal is right.
    const Eigen::Vector2d n = e > 0 ? Eigen::Vector2d(x / e) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d t(-n.y(), n.x());
    const double vn = v.dot(n), vt = v.dot(t);
    const double a0n = r.a_free.dot(n), a0t = r.a_free.dot(t);
    const double Cnn = n.dot(r.mobility * n), Cnt = n.dot(r.mobility * t);
    const double Ctn = t.dot(r.mobility * n), Ctt = t.dot(r.mobility * t);
    const bool lagged = scheme_ == InertiaScheme::lagged;
    const double aln = mem.a_lag.dot(n), alt = mem.a_lag.dot(t);
    const double Cr = s_.clearance_m, K = s_.K_N_per_m, beta = s_.beta_s_per_m;

    // Tangential film force once the normal force is known; `friction` is p Fctt.
    auto tangential = [&](const FilmForce& F, double Fn, double friction) {
        if (lagged) return F.tangential(alt) + friction;
        return (F.Ft0 + friction - F.Mt * (a0t + Ctn * Fn)) / (1.0 + F.Mt * Ctt);
    };

    // Fluid zone: normal and tangential film forces for a trial wall deflection, the wall rates
    // by backward differences from the accepted memory (the paper's section 4.1).
    struct Trial { double Fn, Ft, Xw_dot; };
    auto fluid_trial = [&](double Xw) -> Trial {
        const double Xw_dot = h > 0 ? (Xw - mem.Xw_film) / h : mem.Xw_film_dot;
        const double Xw_ddot = h > 0 ? (Xw_dot - mem.Xw_film_dot) / h : 0.0;
        const double ee = e - Xw;
        const FilmForce F = film(ee, vn - Xw_dot, vt);
        double Fn;
        if (lagged) {
            Fn = F.normal(aln - Xw_ddot);
        } else {
            // Solve Fn = F0n - Mn (a_n - Xw''), Ft = F0t - Mt a_t with a = a_free + C F.
            const double a11 = 1.0 + F.Mn * Cnn, a12 = F.Mn * Cnt;
            const double a21 = F.Mt * Ctn, a22 = 1.0 + F.Mt * Ctt;
            const double b1 = F.Fn0 - F.Mn * (a0n - Xw_ddot), b2 = F.Ft0 - F.Mt * a0t;
            Fn = (b1 * a22 - a12 * b2) / (a11 * a22 - a12 * a21);
        }
        // eq. (15): suction, a film force pulling the tube toward the wall its centre is nearer
        // to (+n), is capped by cavitation. The side is the tube centre's, fixed during the
        // Newton iteration: taking it from the effective centre e - Xw would flip the cap inside
        // the iteration when a violent motion deflects the wall past the centre, and the
        // residual's jump there would pass for a root.
        if (Fn > max_suction_) Fn = max_suction_;
        return {Fn, tangential(F, Fn, 0.0), Xw_dot};
    };
    Trial last{};
    double last_Xw = std::numeric_limits<double>::quiet_NaN();
    auto residual = [&](double Xw) {
        last = fluid_trial(Xw);
        last_Xw = Xw;
        return K * Xw + 1.5 * beta * K * std::abs(Xw) * last.Xw_dot + last.Fn;
    };

    const double lo = e - Cr * (1.0 - kClosure), hi = e + Cr * (1.0 - kClosure);
    double guess = h > 0 ? mem.Xw_film + mem.Xw_film_dot * h : mem.Xw_film;
    if (!(guess > lo && guess < hi)) guess = e;  // effective centre at the hole centre
    const WallSolve ws = solve_wall_deflection(residual, guess, lo, hi, newton_);
    out.newton_iterations = ws.iterations;
    out.ok = ws.converged;

    const double hs = hs_, hr = hr_;
    const double Xw_contact = e - Cr + hr + hs;  // eq. (14)
    const Trial film_balance = last_Xw == ws.Xw ? last : fluid_trial(ws.Xw);
    out.e = e; out.vn = vn; out.vt = vt;
    out.Xw_film = ws.Xw; out.Xw_film_dot = film_balance.Xw_dot;
    out.hx = Cr - e + ws.Xw;
    // The asperities engage when they would push the wall further than the film does, i.e. when
    // the film balance's thickness hx falls to hr + hs; contact ends when the film again holds
    // the wall clear. At either crossing both deflections are equal, so K Xw is continuous.
    if (Xw_contact < ws.Xw) {
        out.zone = Zone::fluid;
        out.Xw = ws.Xw; out.Xw_dot = film_balance.Xw_dot;
        out.Fn = film_balance.Fn; out.Ft = film_balance.Ft;
        out.mu_k = mem.mu_k;
    } else {
        const double gap = s_.contact_zone_gap == ContactZoneGap::film ? out.hx : Cr - e;
        out.zone = gap <= hs ? Zone::full_contact : Zone::transition;
        out.Xw = Xw_contact; out.Xw_dot = vn;
        out.Fn = out.Fn_contact = hunt_crossley(K, beta, Xw_contact, vn);
        out.blend = roughness_blend(gap, hs, hr);
        out.mu_k = mem.in_contact ? mem.mu_k : impact_angle_friction(s_.friction, vn, vt);
        // With the wall riding on the asperities the film thickness stays hr + hs and its
        // squeeze rate is zero; only the tangential film force remains.
        const bool frozen = s_.contact_tangential_film == ContactTangentialFilm::paper_frozen &&
                            out.zone == Zone::full_contact;
        const FilmForce F = film(frozen ? Cr - hs : Cr - hr - hs, 0.0, vt);
        if (out.blend > 0) {
            // The friction that makes the tangential acceleration vanish.
            const double Ft_hold = Ctt > 0 ? -(a0t + Ctn * out.Fn) / Ctt
                                           : std::numeric_limits<double>::infinity();
            const double film_hold = lagged ? F.tangential(alt) : F.Ft0;
            const FrictionForce fr = stick_slip_friction(s_.friction, out.mu_k, std::abs(out.Fn), vt,
                                                         (Ft_hold - film_hold) / out.blend);
            out.stick = fr.stick;
            out.Ft = tangential(F, out.Fn, out.blend * fr.F);
        } else {
            out.Ft = tangential(F, out.Fn, 0.0);
        }
    }
    out.F = out.Fn * n + out.Ft * t;
    return out;
}

SupportMemory Support::commit(const SupportEval& ev, const Eigen::Vector2d& a) {
    SupportMemory m;
    m.Xw_film = ev.Xw_film;
    m.Xw_film_dot = ev.Xw_film_dot;
    m.in_contact = ev.zone != Zone::fluid;
    m.mu_k = ev.mu_k;
    m.a_lag = a;
    return m;
}

}  // namespace hxtube
