// The adaptive, event-locating scheme (dopri5_events): contact onsets found to the event
// tolerance, an error that follows the tolerance, and its keys in the config.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <vector>

#include "hxtube/core/numerics.hpp"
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
    test::tube_2dof(s).stiffness_N_per_m = 0;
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

TEST_CASE("dopri5_events: the error follows the tolerance, whatever the largest step") {
    // The wall deflection's own local error is in the controller's norm: without it a 10 us
    // largest step left a 4e-4 error in the peak force that no tolerance removed.
    auto peak = [](double max_step, double rtol) {
        RunSpec s = adaptive(test::case1(), max_step);
        s.integration.rtol = rtol;
        const RunResult r = run_single(s);
        REQUIRE(r.ok());
        return r.metrics.max_normal_force_N;
    };
    const double ref = peak(2e-5, 1e-10);
    auto err = [&](double max_step, double rtol) { return std::abs(peak(max_step, rtol) - ref) / ref; };
    CHECK(err(1e-5, 1e-7) < 2e-5);
    CHECK(err(2e-5, 1e-5) < 5e-5);
    CHECK(err(2e-5, 1e-8) < err(2e-5, 1e-5) / 30);
    // And with the fixed-step scheme's limit: RK4 is first order here, and its runs at 125 and
    // 62.5 ns extrapolate to 276.6733 N.
    CHECK(ref == test::approx(276.6733).epsilon(3e-6));
}

TEST_CASE("dopri5_events: peak forces converge monotonically as rtol falls to its floor") {
    // Cases 1 and 2 as shipped (8 us largest step), rtol 1e-6 .. 1e-10: each peak moves one way
    // only. A vertex through samples picoseconds apart, or a force noisy on those steps, breaks
    // it at the tightest tolerances.
    for (const char* name : {"configs/case1.json", "configs/case2.json"}) {
        CAPTURE(name);
        RunSpec base = parse_run_config(read_json_file(test::source_path(name))).spec;
        base.integration.scheme = Scheme::dopri5_events;
        std::vector<double> fn, ft;
        for (double rtol = 1e-6; rtol > 0.5 * numerics::kMinRtol; rtol /= 10) {
            RunSpec s = base;
            s.integration.rtol = rtol;
            const RunResult r = run_single(s);
            REQUIRE(r.ok());
            fn.push_back(r.metrics.max_normal_force_N);
            ft.push_back(r.metrics.max_tangential_force_N);
        }
        for (const std::vector<double>* v : {&fn, &ft}) {
            const double direction = v->back() - v->front();
            CHECK(direction != 0);
            for (std::size_t i = 1; i < v->size(); ++i) {
                CAPTURE(i);
                CHECK(((*v)[i] - (*v)[i - 1]) * direction >= 0);
            }
        }
    }
}

TEST_CASE("dopri5_events config: its keys only with it") {
    const auto path = test::config_error_path;
    CHECK(path({{"integration", {{"scheme", "dopri5_events"}, {"rtol", 1e-9}, {"dt_s", 1e-5}}}}) == "(none)");
    CHECK(path({{"integration", {{"rtol", 1e-9}}}}) == "(none)");  // the default scheme is adaptive
    CHECK(path({{"integration", {{"rtol", 1e-11}}}}) == "/integration/rtol");  // below numerics::kMinRtol
    CHECK(path({{"integration", {{"scheme", "rk4_added_mass"}, {"rtol", 1e-9}}}}) == "/integration/rtol");
    CHECK(path({{"integration", {{"scheme", "rk4_lagged"}, {"event_time_tol_s", 1e-9}}}}) == "/integration/event_time_tol_s");
    CHECK(path({{"tube", {{"model", "fe"}}}, {"supports", {{{"node", 10}}}}, {"integration", {{"scheme", "dopri5_events"}}}}) ==
          "(none)");
}
