// The stepped-sine frequency response and its half-power damping ratio, eq. (22), on the one
// case with a closed form: the tube clear of a dry support is a linear oscillator.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <iomanip>

#include "hxtube/analyses/frequency_response.hpp"
#include "test_support.hpp"

using namespace hxtube;

TEST_CASE("stepped sine of a linear oscillator: the half-power damping ratio is the structural one, either scheme") {
    const double zeta = 0.02;
    RunSpec s;
    s.support.wet = false;
    const double w = std::sqrt(test::tube_2dof(s).stiffness_N_per_m / test::tube_2dof(s).mass_kg);
    test::tube_2dof(s).damping_N_s_per_m = 2 * zeta * test::tube_2dof(s).mass_kg * w;
    // 0.1 N: a resonant amplitude of 36 um, far inside the clearance.
    s.loads = test::harmonics({Harmonic{1, 0.1, 85.0}});
    s.keep_history = false;
    FrequencyResponseOptions o;
    o.f_start_Hz = 80;
    o.f_stop_Hz = 91;
    o.num = 12;
    o.refine_levels = 2;
    o.steady_rtol = 1e-5;
    const double f_peak = w / (2 * M_PI) * std::sqrt(1 - 2 * zeta * zeta);
    for (const Scheme scheme : {Scheme::rk4_added_mass, Scheme::dopri5_events}) {
        CAPTURE(static_cast<int>(scheme));
        s.integration.scheme = scheme;
        s.integration.dt_s = scheme == Scheme::dopri5_events ? 1e-4 : 1e-5;
        s.integration.rtol = 1e-6;
        const FrequencyResponse fr = frequency_response(s, o);
        REQUIRE(fr.status == StepStatus::ok);
        REQUIRE(fr.zeta_status == "ok");
        // The half-power bandwidth is 2 zeta f_n to O(zeta^2), here 4e-4; the curve is
        // interpolated between frequencies 0.23 Hz apart at the crossings. Measured: 0.02004
        // (RK4), 0.02001 (adaptive); the peak within 2.4e-4 of f_n sqrt(1 - 2 zeta^2) (the
        // adaptive scheme's amplitudes are sampled at its steps of up to 100 us).
        CHECK(fr.zeta == test::approx(zeta).epsilon(5e-3));
        CHECK(fr.resonant_frequency_Hz == test::approx(f_peak).epsilon(5e-4));
        // Peak amplitude F / (2 zeta k sqrt(1 - zeta^2)).
        CHECK(fr.peak_amplitude_m ==
              test::approx(0.1 / (2 * zeta * test::tube_2dof(s).stiffness_N_per_m * std::sqrt(1 - zeta * zeta))).epsilon(2e-3));
    }
}

namespace {

// Fig. 7's tube and support under a 0.3 N sine along z, from rest at the centre.
RunSpec fig7_tube_at_0_3_N() {
    RunSpec s;
    s.loads = test::harmonics({Harmonic{1, 0.3, 84.0}});
    s.keep_history = false;
    return s;
}

// 84, 85 and 86 Hz, each warm-started from the one below, no refinement.
FrequencyResponseOptions from_84_to_86_Hz() {
    FrequencyResponseOptions o;
    o.f_start_Hz = 84;
    o.f_stop_Hz = 86;
    o.num = 3;
    o.refine_levels = 0;
    return o;
}

// Fig. 7's tube at 0.3 N, stepped from 84 to 85 Hz, below its resonance, on RK4: the 85 Hz point.
FrequencyPoint beating_at_85_Hz(const FrequencyResponseOptions& o) {
    RunSpec s = fig7_tube_at_0_3_N();
    s.integration.scheme = Scheme::rk4_added_mass;
    s.integration.dt_s = 2e-6;
    const FrequencyResponse fr = frequency_response(s, o);
    REQUIRE(fr.status == StepStatus::ok);
    return fr.curve[1];
}

}  // namespace

// Under the sanitizers (test::sanitized) the two convergence tests below are each one run at
// the default settings, for memory errors; converging takes several runs: numbers, not memory.
TEST_CASE("steady state on a beating response, one run under the sanitizers: the default settings reach it" *
          doctest::skip(!test::sanitized())) {
    CHECK(beating_at_85_Hz(from_84_to_86_Hz()).steady);
}

TEST_CASE("steady state on a beating response: chance agreement of two blocks is not accepted" * doctest::skip(test::sanitized())) {
    // The transient beats against the forcing at about 1 Hz, and two 5-cycle blocks can agree
    // on the slow beat long before it has decayed.
    const FrequencyResponseOptions o = from_84_to_86_Hz();
    FrequencyResponseOptions tight = o;
    tight.steady_rtol = 1e-6;
    tight.min_cycles = 200;
    tight.max_cycles = 5000;
    const FrequencyPoint settled = beating_at_85_Hz(tight), by_default = beating_at_85_Hz(o);
    FrequencyResponseOptions one_pair = o;
    one_pair.steady_blocks = 1;  // the test of two blocks alone
    const FrequencyPoint chance = beating_at_85_Hz(one_pair);
    MESSAGE("settled " << settled.amplitude_m << " m after " << settled.cycles << " cycles; default "
            << by_default.amplitude_m << " after " << by_default.cycles << "; one block pair " << chance.amplitude_m
            << " after " << chance.cycles);
    REQUIRE(settled.steady);
    CHECK(by_default.steady);
    CHECK(by_default.amplitude_m == test::approx(settled.amplitude_m).epsilon(2e-3));
    // The single pair is fooled here: this is the case the longer window is for.
    CHECK(std::abs(chance.amplitude_m / settled.amplitude_m - 1) > 5e-3);
}

TEST_CASE("an orbit through the centre, one run under the sanitizers: the default settings" * doctest::skip(!test::sanitized())) {
    CHECK(frequency_response(fig7_tube_at_0_3_N(), from_84_to_86_Hz()).status == StepStatus::ok);
}

TEST_CASE("an orbit through the centre: the fixed-step and adaptive schemes converge to one amplitude" *
          doctest::skip(test::sanitized())) {
    // A diametral motion along z through the hole's centre at 0.3 N: at each crossing the
    // normal reverses, and the wall memory must be carried over as the far wall's deflection
    // (the same deflection vector), not as the near wall's.
    const RunSpec s = fig7_tube_at_0_3_N();
    FrequencyResponseOptions o = from_84_to_86_Hz();
    o.steady_rtol = 1e-6;
    o.min_cycles = 100;
    o.max_cycles = 3000;
    auto amplitude = [&](Scheme scheme, double dt, double rtol) {
        RunSpec r = s;
        r.integration.scheme = scheme;
        r.integration.dt_s = dt;
        r.integration.rtol = rtol;
        const FrequencyResponse fr = frequency_response(r, o);
        REQUIRE(fr.status == StepStatus::ok);
        return fr.curve[1].amplitude_m;
    };
    const double rk_1 = amplitude(Scheme::rk4_added_mass, 1e-6, 0), rk_2 = amplitude(Scheme::rk4_added_mass, 5e-7, 0);
    const double rk_limit = 2 * rk_2 - rk_1;  // first order in dt (docs/PERFORMANCE.md)
    const double dp = amplitude(Scheme::dopri5_events, 8e-6, 1e-9);
    MESSAGE(std::setprecision(10) << "RK4 1 us " << rk_1 << ", 0.5 us " << rk_2 << ", limit " << rk_limit << "; dopri5 " << dp);
    // Measured: dopri5 1.5e-7 below RK4's limit (RK4 at 1 and 0.5 us 3e-8 apart); 3e-5 below
    // with the memory reset to an undeformed wall, 1.7e-4 with the near wall's carried over.
    CHECK(dp == test::approx(rk_limit).epsilon(1e-6));
}
