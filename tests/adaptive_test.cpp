// The adaptive, event-locating scheme (dopri5_events): contact onsets found to the event
// tolerance, higher than first-order convergence on Case 1 where the RK4 schemes are first
// order, and the schemes' limits in the config.
#include <doctest/doctest.h>

#include <cmath>

#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

RunSpec adaptive(RunSpec s, double max_step) {
    s.integration.scheme = Scheme::dopri5_events;
    s.integration.dt_s = max_step;
    s.integration.rtol = 1e-8;
    return s;
}

}  // namespace

TEST_CASE("dopri5_events: a free flight meets the roughness circle at the exact time") {
    // No spring, no film: the tube flies straight at 0.3 m/s until the asperities touch at
    // e = Cr - hs - hr; the event lands on it within event_time_tol_s although the largest step
    // is 50 us (15 um of travel).
    RunSpec s = test::case1();
    s.tube.stiffness_N_per_m = 0;
    s.support.wet = false;
    s.initial << 0.0, 0.0, 0.3, 0.0;
    s.integration.duration_s = 1e-3;
    s = adaptive(s, 5e-5);
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    REQUIRE(!r.metrics.impacts.empty());
    const double t_exact = (s.support.clearance_m - s.support.hs() - s.support.hr()) / 0.3;
    CHECK(std::abs(r.metrics.impacts[0].start_s - t_exact) < 2 * s.integration.event_time_tol_s);
    CHECK(r.integration.steps < 400);
}

TEST_CASE("dopri5_events: Case 1 converges faster than first order in the largest step") {
    // Reference: the same scheme at a quarter of the finest step. The RK4 schemes halve their
    // error when dt halves (docs/PERFORMANCE.md); this one, with the BDF2 wall rate, more.
    const RunResult ref = run_single(adaptive(test::case1(), 2.5e-7));
    const RunResult a = run_single(adaptive(test::case1(), 4e-6)), b = run_single(adaptive(test::case1(), 1e-6));
    REQUIRE((ref.ok() && a.ok() && b.ok()));
    auto err = [&](const RunResult& r) {
        return std::abs(r.metrics.max_normal_force_N - ref.metrics.max_normal_force_N) / ref.metrics.max_normal_force_N;
    };
    CHECK(err(a) < 2e-4);
    CHECK(err(b) < err(a) / 8);  // a quarter of the step: first order would give / 4
    // And it agrees with the fixed-step scheme's converged value (RK4 at 62.5 ns, first order,
    // 276.667 N, within its own error of about 3e-5).
    CHECK(ref.metrics.max_normal_force_N == doctest::Approx(276.667).epsilon(5e-5));
}

TEST_CASE("dopri5_events config: its keys only with it, and not for the fe tube or stepped-sine analyses") {
    auto path = [](const nlohmann::json& j) {
        try { parse_run_config(j); } catch (const ConfigError& e) { return e.path(); }
        return std::string("(none)");
    };
    CHECK(path({{"integration", {{"scheme", "dopri5_events"}, {"rtol", 1e-9}, {"dt_s", 1e-5}}}}) == "(none)");
    CHECK(path({{"integration", {{"rtol", 1e-9}}}}) == "/integration/rtol");
    CHECK(path({{"tube", {{"model", "fe"}}}, {"supports", {{{"node", 10}}}}, {"integration", {{"scheme", "dopri5_events"}}}}) ==
          "/integration/scheme");
}
