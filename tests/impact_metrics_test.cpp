// The metrics observer's sampled signals: peaks and integrals converge at third order on
// uneven steps (the adaptive scheme's), and never reach across a change of force law.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "hxtube/observers/impact_metrics.hpp"

using namespace hxtube;

namespace {

// sin(t) on [0, 3] sampled at steps alternating between h and 0.3 h, so that no sample falls
// on the peak at pi/2.
SampledSignal sampled_sine(double h) {
    SampledSignal s;
    double t = 0;
    for (int i = 0; t <= 3.0; ++i) {
        s.add(t, std::sin(t), i > 0);
        t += i % 2 ? 0.3 * h : h;
    }
    return s;
}

}  // namespace

TEST_CASE("sampled signal: peak and integral converge at third order on uneven steps") {
    // Samples alone give a peak error of order h^2 and the trapezoid an integral error of order
    // h^2: halving h divides those by 4. The parabola through three samples gives 8.
    double peak_err[2], int_err[2];
    double t_last[2];
    for (int k = 0; k < 2; ++k) {
        const double h = 0.1 / (1 << k);
        const SampledSignal s = sampled_sine(h);
        peak_err[k] = std::abs(s.max() - 1.0);
        // The exact integral up to the last sample.
        double t = 0;
        for (int i = 0;; ++i) {
            const double next = t + (i % 2 ? 0.3 * h : h);
            if (next > 3.0) break;
            t = next;
        }
        t_last[k] = t;
        int_err[k] = std::abs(s.integral() - (1.0 - std::cos(t)));
    }
    CAPTURE(peak_err[0]);
    CAPTURE(int_err[0]);
    CHECK(peak_err[0] < 1e-4);
    CHECK(peak_err[1] < peak_err[0] / 6);
    CHECK(int_err[0] < 1e-4);
    CHECK(int_err[1] < int_err[0] / 6);
    CHECK(t_last[1] > 2.9);
}

TEST_CASE("sampled signal: no parabola across a change of force law") {
    // A roof 1 - |t - 1| whose kink is a law change: a parabola through samples on both sides
    // would put the peak above 1 and the integral off by the kink's h^2.
    SampledSignal s;
    const double h = 0.07;
    double exact = 0, t_prev = 0;
    bool first = true;
    for (double t = 0; t <= 2.0; t += h) {
        const bool crossed = !first && t_prev < 1.0 && t >= 1.0;
        if (crossed) {
            // The event: a sample on the kink ends the first law.
            s.add(1.0, 1.0, true);
            exact += 0.5 * (1.0 - t_prev) * (t_prev + 1.0);
            t_prev = 1.0;
        }
        s.add(t, 1.0 - std::abs(t - 1.0), !first && !crossed);
        if (!first) exact += 0.5 * (t - t_prev) * ((1.0 - std::abs(t_prev - 1.0)) + (1.0 - std::abs(t - 1.0)));
        t_prev = t;
        first = false;
    }
    CHECK(s.max() == test::approx(1.0).epsilon(1e-15));
    CHECK(s.integral() == test::approx(exact).epsilon(1e-12));
}

TEST_CASE("impact metrics: no parabola across a zone change, where the paper's frozen film jumps") {
    // In contact throughout (one Support::mode), the tangential force jumps from 120 N to 160 N
    // where full contact begins: the peak is the sample after the jump, not a vertex above it.
    ImpactMetricsObserver obs(ImpactMetricsOptions{});
    const double Ft[] = {100, 120, 160, 150, 140};
    for (int i = 0; i < 5; ++i) {
        SupportEval s;
        s.zone = i < 2 ? Zone::transition : Zone::full_contact;
        s.mode = 1u | 8u;  // in contact, compressive
        s.Fn = s.Fn_contact = -200;
        s.Ft = Ft[i];
        obs.observe(1e-6 * i, i ? 1e-6 : 0.0, s);
    }
    CHECK(obs.result().max_tangential_force_N == 160.0);
}

TEST_CASE("sliding reversals: a change of direction within one stay near the wall, not between passages") {
    ImpactMetricsOptions o;
    o.clearance_m = 1e-4;
    o.reversal_min_eccentricity = 0.9;
    o.reversal_velocity_band_m_per_s = 1e-4;
    auto count = [&](const std::vector<std::pair<double, double>>& e_vt) {
        ImpactMetricsObserver obs(o);
        for (std::size_t i = 0; i < e_vt.size(); ++i) {
            SupportEval s;
            s.e = e_vt[i].first * o.clearance_m;
            s.vt = e_vt[i].second;
            obs.observe(1e-5 * static_cast<double>(i), i ? 1e-5 : 0.0, s);
        }
        return obs.result().sliding_reversal_count;
    };
    // Near the wall sliding one way, away through the centre, near the opposite side sliding the
    // other way (an orbit that never slides back at the wall): no reversal.
    CHECK(count({{0.95, 0.1}, {0.97, 0.1}, {0.5, 0.1}, {0.0, -0.1}, {0.5, -0.1}, {0.96, -0.1}, {0.95, -0.1}}) == 0);
    // One stay that slides back and forth: two reversals; a pause inside the stick band between
    // them is not a reversal of its own.
    CHECK(count({{0.95, 0.1}, {0.96, 1e-5}, {0.97, -0.1}, {0.96, 0.1}}) == 2);
}

TEST_CASE("sampled signal: no vertex through samples picoseconds apart, where noise makes a fake peak") {
    // A rising force sampled 73 ps apart whose middle sample is 0.5 N high by noise: the
    // parabola through the three would put a vertex above every sample.
    SampledSignal s;
    s.add(0.0, 1000.0, false);
    s.add(73e-12, 1000.5, true);
    s.add(146e-12, 1000.2, true);
    CHECK(s.max() == 1000.5);
    // The same shape a microsecond apart is a resolved smooth peak: refined above the samples.
    SampledSignal r;
    r.add(0.0, 1000.0, false);
    r.add(1e-6, 1000.5, true);
    r.add(2e-6, 1000.2, true);
    CHECK(r.max() > 1000.5);
}

TEST_CASE("centre passes: the wall deflection of a step passing the centre off it, not of a diametral or a resolved pass") {
    // A straight pass y = b at v = 0.1 m/s in z, sampled every 1 us (travel 0.1 um a step,
    // no sample on the centre's line), the film deflected 10 um throughout.
    auto deflection = [](double b) {
        ImpactMetricsObserver obs(ImpactMetricsOptions{});
        const double v = 0.1, dt = 1e-6;
        for (int i = 0; i < 40; ++i) {
            const Eigen::Vector2d x(b, v * dt * (i - 19.5));
            SupportEval s;
            s.e = x.norm();
            s.n = x / s.e;
            s.vn = s.n.y() * v;
            s.vt = s.n.x() * v;  // t = (-n_z, n_y)
            s.Xw_film = 1e-5;
            obs.observe(dt * i, i ? dt : 0.0, s);
        }
        return obs.result().centre_pass_deflection_m;
    };
    CHECK(deflection(0.0) == 0.0);         // diametral: the flip is the exact motion at any step
    CHECK(deflection(1e-20) == 0.0);       // clearing the centre by rounding only
    CHECK(deflection(1e-15) == 1e-5);      // any real miss: steps short enough resolve it
    CHECK(deflection(0.03e-6) == 1e-5);    // one step turns the normal by 118 degrees
    CHECK(deflection(0.5e-6) == 0.0);      // every step turns it by under 90 degrees
}

TEST_CASE("sampled signal: an asymmetric peak refined at fourth order, whatever the samples' phase") {
    // t e^-t peaks at t = 1 with a cubic term that moves a parabola's vertex by O(h^3); the
    // cubic through the four samples around the peak errs by O(h^4). Steps alternate h and
    // 0.3 h; the worst error over 40 phases of the samples against the peak, as h halves.
    auto worst = [](double h) {
        double w = 0;
        for (int k = 0; k < 40; ++k) {
            SampledSignal s;
            double t = 1.3 * h * k / 40.0;
            for (int i = 0; t <= 3.0; ++i) {
                s.add(t, t * std::exp(-t), i > 0);
                t += i % 2 ? 0.3 * h : h;
            }
            w = std::max(w, std::abs(s.max() - std::exp(-1.0)));
        }
        return w;
    };
    const double e1 = worst(0.1), e2 = worst(0.05), e3 = worst(0.025);
    CAPTURE(e1);
    CAPTURE(e2);
    CAPTURE(e3);
    // Measured 1.1e-6, 6.9e-8, 4.0e-9 (ratios 16 and 17); the parabola's were 2.5e-5,
    // 3.0e-6, 3.8e-7 (ratios 8).
    CHECK(e1 < 4e-6);
    CHECK(e2 < e1 / 12);
    CHECK(e3 < e2 / 12);
}

TEST_CASE("displacement metrics: a harmonic excursion's peak a, RMS a / sqrt(2), peak e / Cr") {
    // e = a |sin(w t)| over whole half periods on uneven steps: the refined peak is a to the
    // cubic's order and the RMS a / sqrt(2) to the parabola's.
    ImpactMetricsOptions o;
    o.clearance_m = 2e-4;
    const double a = 1.5e-4, w = 2 * M_PI * 50;
    ImpactMetricsObserver obs(o);
    double t = 0, last = 0;
    for (int i = 0; t <= 4 * M_PI / w + 1e-15; ++i) {
        SupportEval s;
        s.e = a * std::abs(std::sin(w * t));
        // Each half period is one force law: the kink at e = 0 is where a new one starts.
        s.mode = static_cast<unsigned>(std::floor(w * t / M_PI + 1e-9)) % 2;
        obs.observe(t, i ? t - last : 0.0, s);
        last = t;
        t += (i % 2 ? 0.7 : 1.3) * 1e-5;
    }
    const ImpactMetrics m = obs.result();
    CHECK(m.max_displacement_m == test::approx(a).epsilon(1e-6));
    // The window ends at the last sample, a little short of the second period's end.
    const double T = m.window_s, mean_sq = a * a * (T / 2 - std::sin(2 * w * T) / (4 * w)) / T;
    CHECK(m.rms_displacement_m == test::approx(std::sqrt(mean_sq)).epsilon(1e-6));
    CHECK(m.rms_displacement_m == test::approx(a / std::sqrt(2.0)).epsilon(1e-2));
    CHECK(m.clearance_m == 2e-4);
}
