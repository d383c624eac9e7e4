// The stepped-sine frequency response and its half-power damping ratio, eq. (22), on the one
// case with a closed form: the tube clear of a dry support is a linear oscillator.
#include <doctest/doctest.h>

#include <cmath>

#include "hxtube/frequency_response.hpp"

using namespace hxtube;

TEST_CASE("stepped sine of a linear oscillator: the half-power damping ratio is the structural one, either scheme") {
    const double zeta = 0.02;
    RunSpec s;
    s.support.wet = false;
    const double w = std::sqrt(s.tube.stiffness_N_per_m / s.tube.mass_kg);
    s.tube.damping_N_s_per_m = 2 * zeta * s.tube.mass_kg * w;
    // 0.1 N: a resonant amplitude of 36 um, far inside the clearance.
    s.excitation.harmonics = {Harmonic{1, 0.1, 85.0}};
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
        CHECK(fr.zeta == doctest::Approx(zeta).epsilon(5e-3));
        CHECK(fr.resonant_frequency_Hz == doctest::Approx(f_peak).epsilon(5e-4));
        // Peak amplitude F / (2 zeta k sqrt(1 - zeta^2)).
        CHECK(fr.peak_amplitude_m ==
              doctest::Approx(0.1 / (2 * zeta * s.tube.stiffness_N_per_m * std::sqrt(1 - zeta * zeta))).epsilon(2e-3));
    }
}
