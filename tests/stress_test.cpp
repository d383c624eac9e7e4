// Randomised stability stress test over the physical ranges of issue 6: no crash, no NaN, no
// penetration beyond the energy bound, every failure with its reason. HXTUBE_STRESS_N sets the
// number of parameter sets (default 10000; the benchmark's long mode uses more).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "approx.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

struct Draw {
    RunSpec spec;
    double energy_in = 0;  // initial energy plus the most work the force can do
};

Draw draw(std::mt19937_64& rng) {
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto logu = [&](double a, double b) { return std::exp(uni(std::log(a), std::log(b))); };
    Draw d;
    RunSpec& s = d.spec;
    s.support.clearance_m = logu(0.05e-3, 1e-3);
    s.support.K_N_per_m = logu(1e5, 1e9);
    s.fluid.viscosity_Pa_s = logu(1e-4, 1.0);
    s.fluid.density_kg_per_m3 = uni(0, 2000);
    s.support.beta_s_per_m = uni(0, 2);
    s.support.friction.mu0 = uni(0, 1);
    s.support.length_over_diameter = uni(0.1, 2.0);
    const double F = uni(0, 1000), f = uni(5, 500);
    s.excitation.harmonics = {Harmonic{0, F * uni(0, 1), f, uni(0, 6.3)}, Harmonic{1, F * uni(0, 1), f * uni(0.3, 3), uni(0, 6.3)}};
    // Any state inside the clearance: radius up to 0.999 Cr, speed up to 1 m/s.
    const double r = s.support.clearance_m * std::sqrt(uni(0, 1)) * 0.999, a = uni(0, 6.3);
    const double v = uni(0, 1), b = uni(0, 6.3);
    s.initial << r * std::cos(a), r * std::sin(a), v * std::cos(b), v * std::sin(b);
    // The step the config validation asks for (w dt <= 0.5), and a few periods of the tube.
    const double w = std::sqrt((s.tube.stiffness_N_per_m + s.support.K_N_per_m) / s.tube.mass_kg);
    s.integration.dt_s = std::min(1e-6, 0.5 / w);
    s.integration.duration_s = 1000 * s.integration.dt_s;
    s.keep_history = false;
    const double m = s.tube.mass_kg, k = s.tube.stiffness_N_per_m;
    // Work of the force: at most |F| times the path, which the speed bound of this energy limits;
    // bounded crudely by |F| * (v0 + |F| T / m) * T.
    const double T = s.integration.duration_s, Fmax = std::abs(s.excitation.harmonics[0].amplitude_N) +
                                                      std::abs(s.excitation.harmonics[1].amplitude_N);
    // The fluid moving with the tube carries kinetic energy too: its added mass near the wall
    // can exceed the tube's.
    const FilmGeometry g{s.support.R(), s.support.clearance_m, s.support.L()};
    const FilmForce f0 = short_film(g, s.fluid, r, 0.0, 0.0);
    const double vn = v * std::cos(b - a), vt = v * std::sin(b - a);
    // A start inside the contact zone has its solid spring compressed already.
    const double Xc0 = std::max(0.0, r - s.support.clearance_m + s.support.hr() + s.support.hs());
    d.energy_in = 0.5 * m * v * v + 0.5 * (f0.Mn * vn * vn + f0.Mt * vt * vt) + 0.5 * k * r * r +
                  0.5 * s.support.K_N_per_m * Xc0 * Xc0 + Fmax * (v + Fmax * T / m) * T;
    return d;
}

struct StressStats {
    long runs = 0, failed = 0, over_bound = 0, lagrangian_over_bound = 0;
    std::map<std::string, long> reasons;
    double worst_without_inertia = 0, worst_with_inertia = 0, worst_lagrangian = 0;
};

// The three film inertias a set runs with.
enum class Inertia { paper, lagrangian, none };

// Each set three times: as drawn (eq. 1's inertia), with the energy-consistent convective
// terms, and without the fluid's inertia (rho = 0). `lagrangian_bound`: assert the energy bound
// with the consistent terms too (else count the runs over it).
StressStats stress(long n, Scheme scheme, bool lagrangian_bound) {
    std::mt19937_64 rng(20261213);
    StressStats st;
    for (long i = 0; i < n; ++i) {
        const Draw d = draw(rng);
        for (const Inertia inertia : {Inertia::paper, Inertia::lagrangian, Inertia::none}) {
            RunSpec spec = d.spec;
            spec.integration.scheme = scheme;
            if (inertia == Inertia::lagrangian) spec.film.convective_inertia = ConvectiveInertia::lagrangian;
            if (inertia == Inertia::none) spec.fluid.density_kg_per_m3 = 0;
            const RunResult r = run_single(spec);
            const ImpactMetrics& m = r.metrics;
            ++st.runs;
            if (!r.ok()) {
                ++st.failed;
                ++st.reasons[describe(r.integration.status)];
                continue;
            }
            CAPTURE(i);
            CAPTURE(static_cast<int>(inertia));
            REQUIRE(std::isfinite(m.max_normal_force_N));
            REQUIRE(std::isfinite(m.max_tangential_force_N));
            REQUIRE(std::isfinite(m.wear_work_rate_W));
            REQUIRE(std::isfinite(m.max_penetration_m));
            // Penetration: the solid spring cannot store more than twice the energy that came in.
            const double ratio = 0.5 * spec.support.K_N_per_m * m.max_penetration_m * m.max_penetration_m / d.energy_in;
            if (inertia == Inertia::paper) {
                st.worst_with_inertia = std::max(st.worst_with_inertia, ratio);
                st.over_bound += ratio > 2.0;
            } else if (inertia == Inertia::lagrangian) {
                st.worst_lagrangian = std::max(st.worst_lagrangian, ratio);
                st.lagrangian_over_bound += ratio > 2.0;
                if (lagrangian_bound) CHECK(ratio <= 2.0);
            } else {
                st.worst_without_inertia = std::max(st.worst_without_inertia, ratio);
                CHECK(ratio <= 2.0);
            }
        }
    }
    MESSAGE(n << " sets x 3, " << st.failed << " failed; stored/input energy at most " << st.worst_without_inertia
              << " without fluid inertia, " << st.worst_lagrangian << " with the lagrangian one ("
              << st.lagrangian_over_bound << " over 2), " << st.worst_with_inertia << " with eq. (1)'s ("
              << st.over_bound << " over 2)");
    for (const auto& [why, count] : st.reasons) MESSAGE("  " << count << " x " << why);
    return st;
}

// The largest wall deflection, relative to the clearance, at an RK4 step that takes the tube
// past the hole's centre (its position turning by more than 90 degrees): where the wall memory's
// flip applies (docs/MODEL.md, "the wall memory at a centre crossing"); 0 if no step does.
double crossing_deflection(RunSpec spec) {
    spec.integration.scheme = Scheme::rk4_added_mass;
    spec.keep_history = true;
    spec.history_every = 1;
    const RunResult r = run_single(spec);
    if (!r.history) return 0;
    const History& h = *r.history;
    const auto &y = h.column(History::index("y")), &z = h.column(History::index("z")), &Xw = h.column(History::index("Xw"));
    double worst = 0;
    for (std::size_t k = 1; k < h.size(); ++k)
        if (y[k] * y[k - 1] + z[k] * z[k - 1] < 0) worst = std::max({worst, std::abs(Xw[k]), std::abs(Xw[k - 1])});
    return worst / spec.support.clearance_m;
}

long sets(long fallback) {
    const char* env = std::getenv("HXTUBE_STRESS_N");
    return env ? std::atol(env) : fallback;
}

}  // namespace

TEST_CASE("randomised stress: 10000 parameter sets over the physical ranges") {
    const long n = sets(10000);
    const StressStats st = stress(n, Scheme::rk4_added_mass, false);
    // Failures are recorded with their reason, and rare: under 2 % of the runs.
    CHECK(st.failed <= st.runs / 50);
    // Eq. (1)'s convective inertia makes energy where the tube leaves the wall fast, most with
    // a dense, nearly inviscid film and a stiff contact (docs/MODEL.md): a few sets store more
    // than twice the input. This guards against it spreading. With the Lagrangian terms the
    // one such set is a 1 us RK4 step unstable on a film 1000 times as viscous as water
    // (docs/STABILITY.md), which the adaptive scheme below holds to the bound.
    CHECK(st.over_bound <= n / 1000);
    CHECK(st.lagrangian_over_bound <= std::max(1L, n / 5000));
}

TEST_CASE("randomised stress, adaptive scheme: the same sets with dopri5_events") {
    // The largest step is the fixed schemes' step; a tenth of the sets (the same draws first).
    const long n = sets(10000) / 10;
    const StressStats st = stress(n, Scheme::dopri5_events, true);
    CHECK(st.failed <= st.runs / 50);
    // Eq. (1)'s inertia stores too much energy in the same sets as with RK4 (2 of the 10000;
    // docs/STABILITY.md); the Lagrangian terms hold the bound in every set (asserted above).
    CHECK(st.over_bound <= std::max(2L, n / 500));
}

TEST_CASE("randomised stress, the schemes against each other: RK4 and dopri5_events agree within their error estimates") {
    // Each set as drawn, run by rk4_added_mass at its step and by dopri5_events (that step its
    // largest), each with its error estimate (a second run at dt/2, or at rtol/10: SchemeTraits).
    const long n = sets(10000) / 10;
    std::mt19937_64 rng(20261213);
    long compared = 0, within = 0, within3 = 0, failed = 0;
    struct Compared { double ratio; long set; double rk, rk_error, dp, dp_error; RunSpec spec; };
    std::vector<Compared> worst;
    for (long i = 0; i < n; ++i) {
        const Draw d = draw(rng);
        struct Estimate { double value = NAN, error = NAN; bool ok = false; };
        // The peak normal force and its estimated error.
        auto estimate = [&](Scheme scheme) {
            RunSpec a = d.spec;
            a.integration.scheme = scheme;
            RunSpec b = a;
            b.integration = refined(a.integration);
            const RunResult ra = run_single(a), rb = run_single(b);
            Estimate e;
            e.ok = ra.ok() && rb.ok();
            if (!e.ok) return e;
            e.value = ra.metrics.max_normal_force_N;
            e.error = estimated_error(scheme, e.value, rb.metrics.max_normal_force_N);
            return e;
        };
        const Estimate rk = estimate(Scheme::rk4_added_mass), dp = estimate(Scheme::dopri5_events);
        if (!rk.ok || !dp.ok) { ++failed; continue; }
        ++compared;
        const double gap = std::abs(rk.value - dp.value);
        const double allowed = rk.error + dp.error + 1e-9 * std::max(std::abs(rk.value), 1.0);
        within += gap <= allowed;
        within3 += gap <= 3 * allowed;
        worst.push_back({gap / allowed, i, rk.value, rk.error, dp.value, dp.error, d.spec});
    }
    std::sort(worst.begin(), worst.end(), [](const Compared& a, const Compared& b) { return a.ratio > b.ratio; });
    MESSAGE(compared << " sets compared (" << failed << " with a failed run): peak Fn within the sum of the estimates in "
                     << within << ", within 3x in " << within3);
    // Measured on all 10000 sets (docs/STABILITY.md): 0.5 % with a failed run; the gap within
    // the estimates' sum in 51 %, within 3x in 95.9 %. Of the suite's sets beyond 3x, most of the
    // worst pass the hole's centre with the wall deflected by 10-80 % of the clearance, where the
    // memory's flip makes the answer depend on how the step falls against the pass; the rest
    // are RK4 estimates of zero and RK4 runs outside their asymptotic range.
    CHECK(compared >= n - n / 50);
    CHECK(within3 >= compared - compared / 16);
    for (std::size_t k = 0; k < std::min<std::size_t>(10, worst.size()); ++k)
        MESSAGE("  set " << worst[k].set << ": gap / estimates " << worst[k].ratio << "; rk4 " << worst[k].rk << " +- "
                          << worst[k].rk_error << " N, dopri5 " << worst[k].dp << " +- " << worst[k].dp_error
                          << " N; deflection at a centre crossing " << crossing_deflection(worst[k].spec) << " Cr");
}

TEST_CASE("a stress set's refinement ladder: RK4 and dopri5_events converge to one peak (set 989, a centre pass with the wall deflected)") {
    // HXTUBE_STRESS_SET picks another set to print (docs/STABILITY.md); set 989's limits are asserted.
    const char* env = std::getenv("HXTUBE_STRESS_SET");
    const long set = env ? std::atol(env) : 989;
    if (!env && test::sanitized()) return;  // 1.4 M steps; the sanitized pass looks for memory errors
    std::mt19937_64 rng(20261213);
    Draw d;
    for (long i = 0; i <= set; ++i) d = draw(rng);
    auto peak = [&](Scheme scheme, double dt_factor, double rtol) {
        RunSpec s = d.spec;
        s.integration.scheme = scheme;
        s.integration.dt_s *= dt_factor;
        s.integration.rtol = rtol;
        const RunResult r = run_single(s);
        REQUIRE(r.ok());
        return r.metrics.max_normal_force_N;
    };
    std::vector<double> rk;
    for (const double k : {1.0, 4.0, 16.0, 64.0, 256.0, 1024.0}) {
        rk.push_back(peak(Scheme::rk4_added_mass, 1 / k, d.spec.integration.rtol));
        MESSAGE("set " << set << ": rk4 at dt/" << k << " " << std::setprecision(8) << rk.back() << " N");
    }
    std::vector<double> dp;
    for (const double rtol : {1e-6, 1e-8, 1e-10}) {
        dp.push_back(peak(Scheme::dopri5_events, 1.0, rtol));
        MESSAGE("set " << set << ": dopri5_events at rtol " << rtol << " " << std::setprecision(8) << dp.back() << " N");
    }
    const double crossing = crossing_deflection(d.spec);
    MESSAGE("set " << set << ": deflection at a centre crossing " << crossing << " Cr");
    if (env) return;
    // Measured: RK4 20.47 N at its step, 8.5178 N at dt/1024; dopri5_events 8.5177 N at every rtol.
    CHECK(crossing > 0.5);
    CHECK(dp.front() == test::approx(dp.back()).epsilon(1e-5));
    CHECK(rk.back() == test::approx(dp.back()).epsilon(1e-4));
}
