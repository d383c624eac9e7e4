// Randomised stability stress test over the physical ranges of issue 6: no crash, no NaN, no
// penetration beyond the energy bound, every failure with its reason. HXTUBE_STRESS_N sets the
// number of parameter sets (default 10000; the benchmark's long mode uses more).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "stress_draws.hpp"
#include "test_support.hpp"

using namespace hxtube;
using test::Draw;
using test::draw;

namespace {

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
    std::mt19937_64 rng(test::kStressSeed);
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

}  // namespace

TEST_CASE("randomised stress: 10000 parameter sets over the physical ranges") {
    const long n = test::stress_sets(10000);
    const StressStats st = stress(n, Scheme::rk4_added_mass, false);
    // Failures are recorded with their reason, and rare: under 2 % of the runs.
    CHECK(st.failed <= st.runs / 50);
    // Eq. (1)'s convective inertia makes energy where the tube leaves the wall fast, most with
    // a dense, nearly inviscid film and a stiff contact (docs/MODEL.md): a few sets store more
    // than twice the input. This guards against it spreading. With the Lagrangian terms the
    // three such sets are 1 us RK4 steps: two unstable on films 160 and 1000 times as viscous
    // as water (their step_rate says so), one RK4's first-order wall memory on a dense,
    // nearly inviscid film and a stiff contact, 3.9 of the input at 1 us and 1.14 at 0.25 us
    // (docs/STABILITY.md); the adaptive schemes below hold all three to the bound.
    CHECK(st.over_bound <= n / 1000);
    CHECK(st.lagrangian_over_bound <= std::max(1L, 3 * n / 10000));
}

TEST_CASE("randomised stress, adaptive scheme: the same sets with dopri5_events") {
    // The largest step is the fixed schemes' step; a tenth of the sets (the same draws first).
    const long n = test::stress_sets(10000) / 10;
    const StressStats st = stress(n, Scheme::dopri5_events, true);
    CHECK(st.failed <= st.runs / 50);
    // Eq. (1)'s inertia stores too much energy in the same sets as with RK4 (2 of the 10000;
    // docs/STABILITY.md); the Lagrangian terms hold the bound in every set (asserted above).
    CHECK(st.over_bound <= std::max(2L, n / 500));
}

TEST_CASE("randomised stress, IMEX scheme: the same sets with ark4_imex_events") {
    // The walls integrated with the tube (docs/STABILITY.md): a tenth of the sets, as above.
    const long n = test::stress_sets(10000) / 10;
    const StressStats st = stress(n, Scheme::ark4_imex_events, true);
    CHECK(st.failed <= st.runs / 50);
    CHECK(st.over_bound <= std::max(2L, n / 500));
}
