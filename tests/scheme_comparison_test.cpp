// The randomised stress test's sets run by RK4 and dopri5_events, each with its error
// estimate: how far the schemes agree, and one set's refinement ladder (docs/STABILITY.md, "The
// schemes against each other").
#include <doctest/doctest.h>

#include "approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <random>
#include <vector>

#include "hxtube/scheme.hpp"
#include "stress_draws.hpp"
#include "test_support.hpp"

using namespace hxtube;
using test::Draw;
using test::draw;

namespace {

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

}  // namespace

TEST_CASE("randomised stress, the schemes against each other: RK4 and dopri5_events agree within their error estimates") {
    // Each set as drawn, run by rk4_added_mass at its step and by dopri5_events (that step its
    // largest), each with its error estimate (a second run at dt/2, or at rtol/10: SchemeTraits).
    const long n = test::stress_sets(10000) / 10;
    std::mt19937_64 rng(test::kStressSeed);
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
    const Draw d = test::draw_set(set);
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
