#include "hxtube/observers/impact_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hxtube/core/numerics.hpp"
#include "hxtube/observers/contact_measures.hpp"
#include "hxtube/observers/step_integral.hpp"

namespace hxtube {

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// p(u) = c0 + c1 u + c2 u^2 + c3 u^3 through (0, f0), (u1, f1), (u2, f2), (u3, f3), from
// Newton's divided differences with 0, u1 and u2 first.
struct Cubic {
    double c0, c1, c2, c3;
    Cubic(double f0, double u1, double f1, double u2, double f2, double u3, double f3) {
        const double d01 = (f1 - f0) / u1, d02 = (f2 - f0) / u2, d03 = (f3 - f0) / u3;
        const double d012 = (d02 - d01) / (u2 - u1), d013 = (d03 - d01) / (u3 - u1);
        const double d0123 = (d013 - d012) / (u3 - u2);
        c0 = f0;
        c1 = d01 - d012 * u1 + d0123 * u1 * u2;
        c2 = d012 - d0123 * (u1 + u2);
        c3 = d0123;
    }
    // The largest value inside [lo, hi]; kNone where p has no interior maximum there.
    // p'(u) = A u^2 + B u + C; the maximum is the root where p'' = 2 A u + B = -sqrt(disc) < 0,
    // written in the form that does not cancel.
    double peak(double lo, double hi) const {
        const double A = 3 * c3, B = 2 * c2, C = c1, disc = B * B - 4 * A * C;
        if (disc < 0 || (A == 0 && B >= 0)) return kNone;
        const double u = B < 0 ? 2 * C / (std::sqrt(disc) - B) : (-B - std::sqrt(disc)) / (2 * A);
        if (!(u >= lo && u <= hi)) return kNone;
        return c0 + u * (c1 + u * (c2 + u * c3));
    }
};

}  // namespace

void SampledSignal::add(double t, double f, bool same_law) {
    max_ = std::max(max_, f);
    smooth_ = same_law ? std::min(smooth_ + 1, 3) : 0;
    const double h = t - t_[0];
    const bool resolved = h >= numerics::kMinPeakRefineStep_s && t_[0] - t_[1] >= numerics::kMinPeakRefineStep_s;
    // The peak of the cubic through the last four samples (u = t - t_[0]), where they lie in one
    // law and are resolved.
    const bool cubic_resolved = smooth_ == 3 && resolved && t_[1] - t_[2] >= numerics::kMinPeakRefineStep_s;
    auto cubic_peak = [&] {
        if (!cubic_resolved) return kNone;
        return Cubic(f_[0], h, f, t_[1] - t_[0], f_[1], t_[2] - t_[0], f_[2]).peak(t_[2] - t_[0], h);
    };
    // A peak after the sample before: here the middle two of the four are the highest, the
    // peak between them and centred; else (the law changed) the refinement made then.
    if (pending_ != kNone) {
        const double c = std::min(f_[0], f_[1]) >= std::max(f, f_[2]) ? cubic_peak() : kNone;
        max_ = std::max(max_, c != kNone ? c : pending_);
        pending_ = kNone;
    }
    if (count_ > 0) {
        double step = 0.5 * h * (f + f_[0]);  // trapezoid
        if (smooth_ >= 2) {
            const double t1 = t_[0], f1 = f_[0], t2 = t_[1], f2 = f_[1];
            const auto [a, b] = parabola_through(t2, f2, t1, f1, t, f);
            step = parabola_step_integral({a, b}, h, f1, f);
            if (resolved && f1 >= f && f1 >= f2) {
                // A sampled maximum at t1. Its parabola errs by O(h^3) (the peak's cubic term
                // moves the vertex), a cubic through four samples by O(h^4), least when centred
                // on the peak: the last four now if the peak lies before t1, else the four
                // after the next sample, or (the law changes first) the last four or the
                // parabola.
                double vertex = f1;
                if (a < 0) {
                    const double u = -b / (2 * a);
                    if (t1 + u >= t2 && t1 + u <= t) vertex = f1 - b * b / (4 * a);
                }
                const double c = cubic_peak();
                if (c != kNone && f2 >= f) max_ = std::max(max_, c);
                else pending_ = c != kNone ? c : vertex;
            }
        }
        integral_ += step;
    }
    count_ = std::min(count_ + 1, 2);
    t_[2] = t_[1]; f_[2] = f_[1];
    t_[1] = t_[0]; f_[1] = f_[0];
    t_[0] = t; f_[0] = f;
}

void ImpactMetricsObserver::observe(double t, double dt, const SupportEval& s) {
    if (t < o_.window_start_s) return;
    const bool contact = in_contact(s);
    const double Fc = contact_force_N(s);
    const double wear = wear_power_W(s);
    if (std::isnan(t_first_)) t_first_ = t;
    const bool same_law = have_prev_ && force_law(s) == prev_law_;
    normal_.add(t, -s.Fn, same_law);
    tangential_.add(t, std::abs(s.Ft), same_law && (s.Ft >= 0) == (prev_Ft_ >= 0));
    wear_.add(t, wear, same_law);
    displacement_.add(t, s.e, same_law);
    displacement_squared_.add(t, s.e * s.e, same_law);
    // Assigned, not accumulated: a signal's maximum may fall when a later sample refines it.
    m_.max_normal_force_N = std::max(0.0, normal_.max());
    m_.max_tangential_force_N = tangential_.max();
    m_.max_displacement_m = displacement_.max();
    if (contact) m_.max_penetration_m = std::max(m_.max_penetration_m, s.Xw);

    if (have_prev_) {
        const double step = std::min(dt, t - t_last_);
        contact_time_ += contact_time_s(prev_contact_, contact, step);
        // Roughness circle crossed outward: interpolate the force linearly in e.
        if (std::isnan(m_.normal_force_at_roughness_entry_N) && prev_e_ < o_.roughness_entry_radius_m &&
            s.e >= o_.roughness_entry_radius_m) {
            const double w = (o_.roughness_entry_radius_m - prev_e_) / (s.e - prev_e_);
            m_.normal_force_at_roughness_entry_N = -(prev_Fn_ + w * (s.Fn - prev_Fn_));
        }
        // The miss distance |x x v| / |v| of the step's line from the centre: e |vt| / |v|.
        const double speed = std::hypot(s.vn, s.vt);
        if (s.n.dot(prev_n_) < 0 && s.e * std::abs(s.vt) > numerics::kCentrePassMissFraction * speed * step * speed)
            m_.centre_pass_deflection_m = std::max({m_.centre_pass_deflection_m, std::abs(s.Xw_film), std::abs(prev_Xw_film_)});
        if (contact && prev_contact_) {
            ImpactRecord& im = m_.impacts.back();
            impact_.add(t, Fc, same_law);
            im.peak_force_N = impact_.max();
            im.impulse_N_s = impact_.integral();
            im.duration_s = t - im.start_s;
        }
    }
    if (contact && !prev_contact_) {
        ++m_.contact_count;
        m_.impacts.push_back({t, 0.0, Fc, 0.0, s.vn});
        impact_.reset();
        impact_.add(t, Fc, false);
    }
    // A reversal is a change of sliding direction within one stay near the wall: leaving the
    // band forgets the direction, so that two passages sliding opposite ways count none.
    if (s.e < o_.reversal_min_eccentricity * o_.clearance_m) {
        last_sign_ = 0;
    } else if (std::abs(s.vt) > o_.reversal_velocity_band_m_per_s) {
        const int sign = s.vt > 0 ? 1 : -1;
        if (last_sign_ != 0 && sign != last_sign_) ++m_.sliding_reversal_count;
        last_sign_ = sign;
    }
    have_prev_ = true;
    prev_e_ = s.e; prev_Fn_ = s.Fn; prev_Ft_ = s.Ft; prev_contact_ = contact;
    prev_n_ = s.n; prev_Xw_film_ = s.Xw_film;
    prev_law_ = force_law(s);
    t_last_ = t;
}

ImpactMetrics ImpactMetricsObserver::result() const {
    ImpactMetrics r = m_;
    r.clearance_m = o_.clearance_m;
    r.window_s = std::isnan(t_first_) ? 0.0 : t_last_ - t_first_;
    if (r.window_s > 0) {
        r.contact_time_fraction = contact_time_ / r.window_s;
        r.wear_work_rate_W = wear_.integral() / r.window_s;
        r.rms_displacement_m = std::sqrt(std::max(0.0, displacement_squared_.integral()) / r.window_s);
    }
    if (!r.impacts.empty()) {
        double sum = 0, sum2 = 0;
        for (const ImpactRecord& im : r.impacts) { sum += im.peak_force_N; sum2 += im.peak_force_N * im.peak_force_N; }
        const double n = static_cast<double>(r.impacts.size());
        r.mean_impact_force_N = sum / n;
        r.rms_impact_force_N = std::sqrt(sum2 / n);
    }
    return r;
}

}  // namespace hxtube
