// The randomised stress test's sets run by RK4 and dopri5_events, each with its error
// estimate: how far the schemes agree, and one set's refinement ladder (docs/ACCURACY.md, "The
// schemes against each other").
#include <doctest/doctest.h>

#include "approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <random>
#include <string>
#include <vector>

#include "hxtube/time/scheme.hpp"
#include "stress_draws.hpp"
#include "test_support.hpp"

using namespace hxtube;
using test::Draw;
using test::draw;

TEST_CASE("randomised stress, the schemes against each other: RK4 and dopri5_events agree within their error estimates") {
    // Each set as drawn, run by rk4_added_mass at its step and by dopri5_events (that step its
    // largest), each with its error estimate (a second run at dt/2, or at rtol/10: SchemeTraits);
    // RK4 also at dt/4, to see whether its refinement converges there.
    const long n = test::stress_sets(10000) / 10;
    std::mt19937_64 rng(test::kStressSeed);
    long compared = 0, within = 0, within3 = 0, failed = 0, flagged = 0, flagged_beyond3 = 0, stalled = 0, unexplained = 0;
    struct Compared { double ratio; long set; double rk, rk_error, dp, dp_error, crossing; };
    std::vector<Compared> worst;
    for (long i = 0; i < n; ++i) {
        const Draw d = draw(rng);
        struct Estimate { double value = NAN, error = NAN, crossing = NAN; bool ok = false, stalled = false; };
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
            e.crossing = ra.metrics.centre_pass_deflection_m / a.support.clearance_m;
            if (!traits(scheme).adaptive) {
                // The difference between dt/2 and dt/4 not below that between dt and dt/2: the
                // steps are outside the range where the estimate's order holds.
                RunSpec c = b;
                c.integration = refined(b.integration);
                const RunResult rc = run_single(c);
                const double fine = rb.metrics.max_normal_force_N;
                e.stalled = rc.ok() && std::abs(fine - rc.metrics.max_normal_force_N) > std::abs(e.value - fine);
            }
            return e;
        };
        const Estimate rk = estimate(Scheme::rk4_added_mass), dp = estimate(Scheme::dopri5_events);
        if (!rk.ok || !dp.ok) { ++failed; continue; }
        ++compared;
        const double gap = std::abs(rk.value - dp.value);
        const double allowed = rk.error + dp.error + 1e-9 * std::max(std::abs(rk.value), 1.0);
        within += gap <= allowed;
        within3 += gap <= 3 * allowed;
        flagged += rk.crossing > 0.01;
        flagged_beyond3 += gap > 3 * allowed && rk.crossing > 0.01;
        stalled += rk.stalled;
        unexplained += gap > 3 * allowed && !(rk.crossing > 0.01) && !rk.stalled;
        worst.push_back({gap / allowed, i, rk.value, rk.error, dp.value, dp.error, rk.crossing});
    }
    std::sort(worst.begin(), worst.end(), [](const Compared& a, const Compared& b) { return a.ratio > b.ratio; });
    MESSAGE(compared << " sets compared (" << failed << " with a failed run): peak Fn within the sum of the estimates in "
                     << within << ", within 3x in " << within3 << "; rk4's centre_pass_deflection above 0.01 Cr in "
                     << flagged << ", " << flagged_beyond3 << " of them beyond 3x; rk4's refinement stalled at dt/4 in "
                     << stalled << "; beyond 3x and neither: " << unexplained);
    // Measured on all 10000 sets (docs/ACCURACY.md): 0.5 % with a failed run; the gap within
    // the estimates' sum in 51 %, within 3x in 95.9 %. Of the suite's sets beyond 3x, most of the
    // worst pass the hole's centre with the wall deflected by 10-80 % of the clearance, where the
    // memory's flip makes the answer depend on how the step falls against the pass; the rest
    // are RK4 estimates of zero and RK4 runs outside their asymptotic range.
    CHECK(compared >= n - n / 50);
    CHECK(within3 >= compared - compared / 16);
    // centre_pass_deflection tells the step-dependent runs apart (measured on the suite's sets:
    // 16 of 47 flagged beyond 3x, 20 of 945 others): flagged sets miss their estimates far more
    // often, the others within 3x but for 1 in 25.
    const long beyond3 = compared - within3, unflagged = compared - flagged;
    REQUIRE(flagged > 0);
    CHECK(static_cast<double>(flagged_beyond3) / flagged > 5.0 * (beyond3 - flagged_beyond3) / unflagged);
    CHECK(beyond3 - flagged_beyond3 <= unflagged / 25);
    // Nearly every set beyond 3x is one of the two: a step-dependent centre pass, or RK4
    // refinement that does not converge between dt and dt/4 (measured: 36 of the suite's 36, with
    // 47 and 89 flagged; 367 of 405 on all 10000), so the diagnostics say when not to trust an
    // estimate.
    CHECK(unexplained <= compared / 100);
    for (std::size_t k = 0; k < std::min<std::size_t>(10, worst.size()); ++k)
        MESSAGE("  set " << worst[k].set << ": gap / estimates " << worst[k].ratio << "; rk4 " << worst[k].rk << " +- "
                          << worst[k].rk_error << " N, dopri5 " << worst[k].dp << " +- " << worst[k].dp_error
                          << " N; rk4's centre_pass_deflection " << worst[k].crossing << " Cr");
}

namespace {

// HXTUBE_STRESS_SET picks a set whose ladder is printed rather than set 989's asserted
// (docs/ACCURACY.md); HXTUBE_STRESS_INERTIA=lagrangian runs it with the Lagrangian convective inertia.
const char* const kStressSet = std::getenv("HXTUBE_STRESS_SET");

ImpactMetrics run_refined(const RunSpec& spec, Scheme scheme, double dt_factor, double rtol) {
    RunSpec s = spec;
    s.integration.scheme = scheme;
    s.integration.dt_s *= dt_factor;
    s.integration.rtol = rtol;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    return r.metrics;
}

// A set's peak normal force and centre-pass deflection (in Cr) down RK4's step ladder and
// dopri5_events' rtol ladder, each rung printed.
struct Ladder {
    std::vector<double> rk, rk_crossing, dp, dp_crossing;
};

Ladder refinement_ladder(long set, const RunSpec& spec) {
    const double Cr = spec.support.clearance_m;
    Ladder l;
    for (const double k : {1.0, 4.0, 16.0, 64.0, 256.0, 1024.0}) {
        const ImpactMetrics m = run_refined(spec, Scheme::rk4_added_mass, 1 / k, spec.integration.rtol);
        l.rk.push_back(m.max_normal_force_N);
        l.rk_crossing.push_back(m.centre_pass_deflection_m / Cr);
        MESSAGE("set " << set << ": rk4 at dt/" << k << " " << std::setprecision(8) << l.rk.back()
                       << " N, centre_pass_deflection " << l.rk_crossing.back() << " Cr");
    }
    for (const double rtol : {1e-6, 1e-8, 1e-10}) {
        const ImpactMetrics m = run_refined(spec, Scheme::dopri5_events, 1.0, rtol);
        l.dp.push_back(m.max_normal_force_N);
        l.dp_crossing.push_back(m.centre_pass_deflection_m / Cr);
        MESSAGE("set " << set << ": dopri5_events at rtol " << rtol << " " << std::setprecision(8) << l.dp.back()
                       << " N, centre_pass_deflection " << l.dp_crossing.back() << " Cr");
    }
    return l;
}

}  // namespace

// 1.4 M steps: skipped under the sanitizers (test::sanitized), which look for memory errors.
TEST_CASE("a stress set's refinement ladder: RK4 and dopri5_events converge to one peak (set 989, a centre pass with the wall deflected)" *
          doctest::skip(kStressSet || test::sanitized())) {
    const Ladder l = refinement_ladder(989, test::draw_set(989).spec);
    // Measured: RK4 20.47 N at its step, which passes the centre with the wall deflected 0.76 Cr,
    // 8.5178 N at dt/1024, whose steps resolve the pass; dopri5_events 8.5177 N at every rtol.
    CHECK(l.rk_crossing.front() > 0.5);
    CHECK(l.rk_crossing.back() == 0.0);
    CHECK(l.dp_crossing.back() == 0.0);
    CHECK(l.dp.front() == test::approx(l.dp.back()).epsilon(1e-5));
    CHECK(l.rk.back() == test::approx(l.dp.back()).epsilon(1e-4));
}

TEST_CASE("HXTUBE_STRESS_SET: that stress set's refinement ladder printed, and ark4_imex_events' rtol ladder" *
          doctest::skip(!kStressSet)) {
    const long set = std::atol(kStressSet);
    RunSpec spec = test::draw_set(set).spec;
    const char* inertia = std::getenv("HXTUBE_STRESS_INERTIA");
    if (inertia && std::string(inertia) == "lagrangian") spec.film.convective_inertia = ConvectiveInertia::lagrangian;
    refinement_ladder(set, spec);
    for (const double rtol : {1e-6, 1e-7, 1e-8, 1e-10})
        MESSAGE("set " << set << ": ark4_imex_events at rtol " << rtol << " " << std::setprecision(8)
                       << run_refined(spec, Scheme::ark4_imex_events, 1.0, rtol).max_normal_force_N << " N");
}

// HXTUBE_STRESS_REFERENCE_N sets the number of sets (docs/ACCURACY.md); without it the
// references' steps are skipped under the sanitizers (test::sanitized): numbers, not memory.
const char* const kReferenceSets = std::getenv("HXTUBE_STRESS_REFERENCE_N");

TEST_CASE("randomised stress, each scheme against a converged reference: ark4_imex_events within its estimate" *
          doctest::skip(!kReferenceSets && test::sanitized())) {
    // The reference: ark4_imex_events and dopri5_events at rtol 1e-10 and an eighth of the
    // largest step, where they agree to 1e-5 (else the set is left out). Each scheme at its
    // defaults with its error estimate; a miss below 1e-6 of the peak is within the references'
    // own resolution.
    const long n = kReferenceSets ? std::atol(kReferenceSets) : 20;
    std::mt19937_64 rng(test::kStressSeed);
    struct Tally { long compared = 0, within = 0, within3 = 0; double worst = 0; };
    std::vector<std::pair<Scheme, Tally>> tally{{Scheme::rk4_added_mass, {}}, {Scheme::dopri5_events, {}},
                                                {Scheme::ark4_imex_events, {}}};
    long references = 0;
    for (long i = 0; i < n; ++i) {
        const Draw d = draw(rng);
        auto reference = [&](Scheme s) {
            RunSpec a = d.spec;
            a.integration.scheme = s;
            a.integration.rtol = 1e-10;
            a.integration.dt_s /= 8;
            return run_single(a);
        };
        const RunResult ra = reference(Scheme::ark4_imex_events), rd = reference(Scheme::dopri5_events);
        const double ref = ra.metrics.max_normal_force_N;
        if (!ra.ok() || !rd.ok() || std::abs(ref - rd.metrics.max_normal_force_N) > 1e-5 * std::max(1.0, std::abs(ref))) continue;
        ++references;
        for (auto& [scheme, t] : tally) {
            RunSpec a = d.spec;
            a.integration.scheme = scheme;
            RunSpec b = a;
            b.integration = refined(a.integration);
            const RunResult r1 = run_single(a), r2 = run_single(b);
            if (!r1.ok() || !r2.ok()) continue;
            const double m = r1.metrics.max_normal_force_N, miss = std::abs(m - ref);
            const double allowed = estimated_error(scheme, m, r2.metrics.max_normal_force_N) + 1e-6 * std::max(1.0, std::abs(ref));
            ++t.compared;
            t.within += miss <= allowed;
            t.within3 += miss <= 3 * allowed;
            t.worst = std::max(t.worst, miss / allowed);
        }
    }
    MESSAGE(references << " of " << n << " sets with a reference");
    for (const auto& [scheme, t] : tally)
        MESSAGE("  " << std::string(traits(scheme).name) << ": within its estimate in " << t.within << " of " << t.compared
                     << ", within 3x in " << t.within3 << ", worst " << t.worst << "x");
    REQUIRE(references >= n - n / 10);
    const Tally& ark = tally.back().second;
    CHECK(ark.compared == references);
    CHECK(ark.within3 >= ark.compared - ark.compared / 50);
}
