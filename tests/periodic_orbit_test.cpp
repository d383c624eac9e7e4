// Periodic orbits by shooting and the continued frequency response, on the case with a closed
// form (the tube clear of a dry support is a linear oscillator), and the shooting method's
// config checks.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <utility>
#include <vector>

#include "config_reader.hpp"
#include "hxtube/analyses/frequency_response.hpp"
#include "hxtube/analyses/periodic_orbit.hpp"
#include "run/sweep_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

constexpr double kZeta = 0.02;

// The paper's tube with 2 % structural damping in a dry hole its 0.1 N response (36 um) never
// reaches, on fixed RK4 steps.
RunSpec linear_tube() {
    RunSpec s;
    s.support.wet = false;
    const double w = std::sqrt(test::tube_2dof(s).stiffness_N_per_m / test::tube_2dof(s).mass_kg);
    test::tube_2dof(s).damping_N_s_per_m = 2 * kZeta * test::tube_2dof(s).mass_kg * w;
    s.loads = test::harmonics({Harmonic{1, 0.1, 85.0}});
    s.integration.scheme = Scheme::rk4_added_mass;
    s.integration.dt_s = 1e-5;
    s.keep_history = false;
    return s;
}

double natural_frequency_rad(const RunSpec& s) { return std::sqrt(test::tube_2dof(s).stiffness_N_per_m / test::tube_2dof(s).mass_kg); }

// Shooting over a band (70-100 Hz unless told) with `num` grid frequencies.
FrequencyResponseOptions shooting_band(int num, double f_start_Hz = 70, double f_stop_Hz = 100) {
    FrequencyResponseOptions o;
    o.method = FrequencyMethod::shooting;
    o.f_start_Hz = f_start_Hz;
    o.f_stop_Hz = f_stop_Hz;
    o.num = num;
    return o;
}

}  // namespace

TEST_CASE("shooting, linear oscillator: the orbit is periodic to the tolerance, its multipliers exp((-zeta +- i sqrt(1 - zeta^2)) w_n T)") {
    const RunSpec s = linear_tube();
    const double f = 80.0;
    const int n = 1250;  // 10 us steps
    // The whole period's map, and the half-period map whose Jacobian squared is the monodromy.
    for (const bool half : {false, true}) {
        CAPTURE(half);
        const PeriodMap map(s, 0, f, n, half);
        CHECK(map.maps_per_period() == (half ? 2 : 1));
        ShootingOptions o;
        const PeriodicOrbit orbit = find_periodic_orbit(map, OrbitStart{}, o);
        REQUIRE(orbit.converged);
        CHECK(orbit.residual <= o.newton_tol);
        // One more period from the orbit's start returns to it.
        const PeriodResult again = map(orbit.start);
        const Eigen::Vector4d g = ((again.x_end - orbit.start.x).array() / map.scale().array()).matrix();
        CHECK(g.cwiseAbs().maxCoeff() <= o.newton_tol);
        // The amplitude is the forced response's, F / |k - m w^2 + i c w| (RK4 at w dt = 0.005).
        const double w = 2 * std::numbers::pi * f, k = test::tube_2dof(s).stiffness_N_per_m, m = test::tube_2dof(s).mass_kg, c = test::tube_2dof(s).damping_N_s_per_m;
        CHECK(orbit.period.amplitude_m == test::approx(0.1 / std::abs(std::complex<double>(k - m * w * w, c * w))).epsilon(1e-4));
        // y and z are one oscillator each: each multiplier of the pair twice.
        const double wn = natural_frequency_rad(s), T = 1 / f;
        const std::complex<double> expected = std::exp(std::complex<double>(-kZeta, std::sqrt(1 - kZeta * kZeta)) * wn * T);
        int matched = 0;
        for (const auto& mu : orbit.multipliers) {
            CAPTURE(mu);
            const double d = std::min(std::abs(mu - expected), std::abs(mu - std::conj(expected)));
            CHECK(d < 1e-3);
            matched += d < 1e-3;
        }
        CHECK(matched == 4);
        CHECK(orbit.max_multiplier == test::approx(std::exp(-kZeta * wn * T)).epsilon(1e-3));
        CHECK(is_stable(orbit.max_multiplier));
    }
}

TEST_CASE("shooting, linear oscillator: the continued branch gives the half-power damping ratio, every orbit stable") {
    const RunSpec s = linear_tube();
    const FrequencyResponseOptions o = shooting_band(16);
    const FrequencyResponse fr = frequency_response(s, o);
    REQUIRE(fr.status == StepStatus::ok);
    REQUIRE(fr.zeta_status == "ok");
    // Exact half-power points of |H|: w^2 = w_n^2 (1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2)),
    // the peak at w_n sqrt(1 - 2 zeta^2).
    const double fn = natural_frequency_rad(s) / (2 * std::numbers::pi);
    const double root = 2 * kZeta * std::sqrt(1 - kZeta * kZeta);
    const double f1 = fn * std::sqrt(1 - 2 * kZeta * kZeta - root), f2 = fn * std::sqrt(1 - 2 * kZeta * kZeta + root);
    const double fr_exact = fn * std::sqrt(1 - 2 * kZeta * kZeta);
    CHECK(fr.resonant_frequency_Hz == test::approx(fr_exact).epsilon(1e-3));
    CHECK(fr.half_power_low_Hz == test::approx(f1).epsilon(2e-4));
    CHECK(fr.half_power_high_Hz == test::approx(f2).epsilon(2e-4));
    CHECK(fr.zeta == test::approx((f2 - f1) / (2 * fr_exact)).epsilon(5e-3));
    // A linear oscillator's branch has no fold, and its downward sweep is its upward one.
    CHECK(fr.folds == 0);
    CHECK(fr.zeta_downward == test::approx(fr.zeta));
    CHECK(fr.fallbacks == 0);
    CHECK(std::isnan(fr.period_doubling_Hz));
    // Ordered along the branch, rising in frequency, each orbit stable with |mu| = exp(-zeta w_n / f).
    for (std::size_t i = 0; i < fr.curve.size(); ++i) {
        const FrequencyPoint& p = fr.curve[i];
        CAPTURE(p.frequency_Hz);
        CHECK(p.method == "shooting");
        CHECK(p.stable == 1);
        CHECK(p.max_multiplier == test::approx(std::exp(-kZeta * 2 * std::numbers::pi * fn / p.frequency_Hz)).epsilon(1e-3));
        if (i > 0) CHECK(p.frequency_Hz > fr.curve[i - 1].frequency_Hz);
    }
    CHECK(fr.curve.front().frequency_Hz == o.f_start_Hz);
    CHECK(fr.curve.back().frequency_Hz >= o.f_stop_Hz);
}

TEST_CASE("shooting, an orbit through the centre of a wet hole: the period map is smooth where the crossing moves between steps") {
    // Fig. 7's tube at 0.3 N and 85 Hz: a diametral orbit along z, through the hole's centre twice
    // a period. Starts slid along the orbit by 0 to 2 steps move each crossing across two step
    // boundaries; the wall memory is carried through the centre with its sign flipped, so the end
    // of the period is smooth in the slide. Measured: second differences of x(T) 1.7e-8 (typical
    // scale) against first differences of 2.2e-4 everywhere; with the memory reset to an
    // undeformed wall they were 6.5e-5 at the samples around each crossing's step change.
    RunSpec s;
    s.loads = test::harmonics({Harmonic{1, 0.3, 85.0}});
    s.integration.scheme = Scheme::rk4_added_mass;
    s.keep_history = false;
    const int n = 735;  // 16 us steps
    for (const bool half : {false, true}) {  // the half-period map: one crossing instead of two
        CAPTURE(half);
        const PeriodMap map(s, 0, 85.0, n, half);
        // Newton from the settled response (from rest it would need the transient's hundred periods).
        const SettledFrequency settled = settle_frequency(s, FrequencyResponseOptions{}, 85.0,
                                                          start_trajectory(make_tube_2dof(s), s.initial, 0.0), map.start_time_s());
        const PeriodicOrbit orbit = find_periodic_orbit(map, OrbitStart{settled.end.x, settled.end.mem}, ShootingOptions{});
        REQUIRE(orbit.converged);
        CHECK(orbit.max_multiplier < 1.0);
        CHECK(orbit.period.amplitude_m > 0.5 * s.support.clearance_m);  // a large orbit, through the centre...
        CHECK(orbit.period.amplitude_m < s.support.clearance_m);        // ...clear of the wall
        const Eigen::Vector4d velocity = settled.end.ev.dxdt;
        const double h = 1.0 / (85.0 * n);
        const int samples = 40;
        std::vector<Eigen::Vector4d> ends;
        for (int i = 0; i <= samples; ++i) {
            OrbitStart p = orbit.start;
            p.x += (2.0 * h * i / samples) * velocity;
            ends.push_back((map(p).x_end.array() / map.scale().array()).matrix());
        }
        double first = 0, second = 0;
        for (int i = 1; i < samples; ++i) {
            first = std::max(first, (ends[i] - ends[i - 1]).cwiseAbs().maxCoeff());
            second = std::max(second, (ends[i + 1] - 2 * ends[i] + ends[i - 1]).cwiseAbs().maxCoeff());
        }
        MESSAGE("largest first difference " << first << ", second " << second);
        CHECK(second < 1e-3 * first);
    }
}

namespace {

// A hardening impact oscillator: the paper's tube, 1 % damped, between a frictionless pair of
// dry flat bars 50 um off (soft bars, 2e5 N/m), under 0.1 N, whose free response (72 um) hits
// them: the impacting branch bends up to a fold, its unstable middle part comes back down to
// the grazing of the bars, and below that the free response carries on.
RunSpec hardening_tube() {
    RunSpec s;
    s.support.geometry = SupportGeometry::flat_bar;
    s.support.wet = false;
    s.support.bar_normal_deg = 90;
    s.support.clearance_m = 50e-6;
    s.support.K_N_per_m = 2e5;
    s.support.friction.mu0 = 0;
    test::tube_2dof(s).damping_N_s_per_m = 2 * 0.01 * test::tube_2dof(s).mass_kg * std::sqrt(test::tube_2dof(s).stiffness_N_per_m / test::tube_2dof(s).mass_kg);
    s.loads = test::harmonics({Harmonic{1, 0.1, 70.0}});
    s.integration.scheme = Scheme::rk4_added_mass;
    s.integration.dt_s = 16e-6;
    s.keep_history = false;
    return s;
}

FrequencyResponseOptions hardening_band() { return shooting_band(31, 70, 130); }

// The hardening tube's branch by shooting, computed once for the two tests that read it.
const FrequencyResponse& hardening_branch() {
    static const FrequencyResponse branch = frequency_response(hardening_tube(), hardening_band());
    return branch;
}

}  // namespace

TEST_CASE("shooting, a hardening impact oscillator: two folds on the half-period map, the branch unstable between them") {
    const RunSpec s = hardening_tube();
    const FrequencyResponse& branch = hardening_branch();
    REQUIRE(branch.status == StepStatus::ok);
    MESSAGE("folds " << branch.folds << ": up " << branch.fold_upward_Hz << " Hz, down " << branch.fold_downward_Hz << " Hz");
    // The fold at the top of the impacting branch, and the corner where its unstable part
    // meets the free response at the grazing of the bars; the restart above the top fold is
    // time-marched (Newton from the fold's orbit does not reach the other branch).
    REQUIRE(branch.folds == 2);
    CHECK(branch.fallbacks <= 1);
    CHECK(branch.fold_downward_Hz < branch.fold_upward_Hz);
    // Stable up to the top fold, unstable back down to the grazing, stable below it.
    int unstable = 0;
    for (const FrequencyPoint& p : branch.curve) {
        unstable += p.stable == 0;
        if (p.frequency_Hz < branch.fold_downward_Hz - 0.5 || p.frequency_Hz > branch.fold_upward_Hz + 0.5) CHECK(p.stable == 1);
    }
    CHECK(unstable > 5);
    CHECK(branch.zeta_downward != test::approx(branch.zeta));
    // The system is symmetric, so the branch was followed on the half-period map, and there is
    // no symmetry breaking (impacts on both bars alike).
    CHECK(half_period_symmetric(s, 0));
    CHECK(std::isnan(branch.symmetry_breaking_Hz));
}

// Numbers of other runs (whose code the other shooting tests exercise): not what the sanitizers
// look for, and 30x slower there (test::sanitized).
TEST_CASE("shooting, a hardening impact oscillator: the whole period's map gives the same folds, and upward and downward stepped sines differ exactly between them" *
          doctest::skip(test::sanitized())) {
    const RunSpec s = hardening_tube();
    const FrequencyResponse& branch = hardening_branch();
    REQUIRE(branch.folds == 2);
    // The same orbits within Newton's tolerance, so the same folds and damping ratios.
    FrequencyResponseOptions whole_period = hardening_band();
    whole_period.shooting.half_period_symmetry = false;
    const FrequencyResponse whole = frequency_response(s, whole_period);
    REQUIRE(whole.folds == 2);
    CHECK(whole.fold_upward_Hz == test::approx(branch.fold_upward_Hz).epsilon(1e-4));
    CHECK(whole.fold_downward_Hz == test::approx(branch.fold_downward_Hz).epsilon(1e-4));
    CHECK(whole.zeta == test::approx(branch.zeta).epsilon(1e-3));
    CHECK(whole.zeta_downward == test::approx(branch.zeta_downward).epsilon(1e-3));
    FrequencyResponseOptions sine;
    sine.f_start_Hz = 70;
    sine.f_stop_Hz = 130;
    sine.num = 61;  // 1 Hz steps
    sine.refine_levels = 0;
    const FrequencyResponse up = frequency_response(s, sine);
    sine.downward = true;
    const FrequencyResponse down = frequency_response(s, sine);
    REQUIRE(up.curve.size() == down.curve.size());
    // The two sweeps part where the upward one is on the impacting branch and the downward one
    // on the free response: between the folds, to a frequency step at either end (a step near a
    // fold can shake the orbit off its shrinking basin a step early). Measured: they differ from
    // 87 to 101 Hz, the folds at 86.46 and 102.29 Hz.
    double low = INFINITY, high = -INFINITY;
    for (std::size_t i = 0; i < up.curve.size(); ++i) {
        const double f = up.curve[i].frequency_Hz;
        REQUIRE(down.curve[i].frequency_Hz == f);
        if (std::abs(up.curve[i].amplitude_m - down.curve[i].amplitude_m) > 0.1 * up.curve[i].amplitude_m) {
            low = std::min(low, f);
            high = std::max(high, f);
        }
    }
    MESSAGE("the stepped sines differ from " << low << " to " << high << " Hz");
    CHECK(low >= branch.fold_downward_Hz);
    CHECK(low <= branch.fold_downward_Hz + 1.0);
    CHECK(high <= branch.fold_upward_Hz);
    CHECK(high >= branch.fold_upward_Hz - 2.0);
}

TEST_CASE("shooting, half-period symmetry: only a centrally symmetric support under the one harmonic alone") {
    RunSpec s = hardening_tube();
    CHECK(half_period_symmetric(s, 0));
    s.support.geometry = SupportGeometry::circular;
    CHECK(half_period_symmetric(s, 0));
    RunSpec second = s;  // a second harmonic, even of the same frequency, is another force
    second.loads.push_back(test::harmonics({Harmonic{0, 0.05, 70.0}}).front());
    CHECK_FALSE(half_period_symmetric(second, 0));
    test::harmonic_to_edit(second.loads, 1).amplitude_N = 0;  // off: no force
    CHECK(half_period_symmetric(second, 0));
    RunSpec windowed = s;
    test::harmonic_to_edit(windowed.loads, 0).duration_s = 1.0;
    CHECK_FALSE(half_period_symmetric(windowed, 0));
    RunSpec noisy = s;
    noisy.loads.push_back(std::make_shared<RandomLoad>(point_load(RandomForceSpec{}, 0)));
    CHECK_FALSE(half_period_symmetric(noisy, 0));
    CHECK_FALSE(half_period_symmetric(s, 1));
    // Where it does not hold, the map is the whole period's whatever is asked.
    test::harmonic_to_edit(second.loads, 1).amplitude_N = 0.05;
    CHECK(PeriodMap(second, 0, 70.0, 100, true).maps_per_period() == 1);
    CHECK(PeriodMap(s, 0, 70.0, 100, true).maps_per_period() == 2);
    CHECK(PeriodMap(s, 0, 70.0, 100, false).maps_per_period() == 1);
}

TEST_CASE("shooting, symmetry breaking: stiff bars hit hard hold the tube on one side, which the half-period map flags") {
    // The hardening tube's bars 100x stiffer, under 1 N: from 70 Hz up the symmetric orbit,
    // hitting both bars alike, is unstable (the half map's multiplier passes -1: a pitchfork),
    // and the tube moves on to motions that hit one bar otherwise than the other (above it, an
    // irregular vibro-impact motion: measured by time marching at 70-76 Hz).
    RunSpec s = hardening_tube();
    s.support.K_N_per_m = 2e7;
    s.loads = test::harmonics({Harmonic{1, 1.0, 60.0}});
    const FrequencyResponseOptions o = shooting_band(11, 60, 80);
    const FrequencyResponse branch = frequency_response(s, o);
    REQUIRE(branch.status == StepStatus::ok);
    MESSAGE("symmetry breaking at " << branch.symmetry_breaking_Hz << " Hz");
    REQUIRE(branch.symmetry_breaking_Hz > 65);
    CHECK(branch.symmetry_breaking_Hz < 75);
    CHECK(std::isnan(branch.period_doubling_Hz));
    // At 71 Hz: the symmetric orbit (Newton on the half map from the settled, still symmetric
    // response at 69 Hz) is a fixed point of the whole period's map too, where its largest
    // multiplier is the square of the half map's real one below -1: real and above 1, no fold.
    // Iterated, the whole period's map leaves it for motions that are not symmetric.
    FrequencyResponseOptions from69;
    from69.f_start_Hz = 69.0;
    const int n = steps_per_period(s, from69);
    const PeriodMap below(s, 0, 69.0, n, true), half(s, 0, 71.0, n, true), whole(s, 0, 71.0, n, false);
    REQUIRE(half.maps_per_period() == 2);
    const SettledFrequency settled = settle_frequency(s, FrequencyResponseOptions{}, 69.0,
                                                      start_trajectory(make_tube_2dof(s), s.initial, 0.0), below.start_time_s());
    const PeriodicOrbit at69 = find_periodic_orbit(below, OrbitStart{settled.end.x, settled.end.mem}, ShootingOptions{});
    REQUIRE(at69.converged);
    CHECK(is_stable(at69.max_multiplier));
    // Newton frequency by frequency (a quarter Hz apart) up to 71 Hz.
    PeriodicOrbit symmetric = at69;
    for (double f = 69.25; f <= 71.0; f += 0.25) {
        symmetric = find_periodic_orbit(PeriodMap(s, 0, f, n, true), symmetric.start, ShootingOptions{});
        CAPTURE(f);
        REQUIRE(symmetric.converged);
    }
    CHECK(breaks_symmetry(symmetric.jacobian));
    CHECK_FALSE(is_stable(symmetric.max_multiplier));
    // Differenced at a step the whole period's strong growth (60x) leaves linear, 1e-7: the
    // same real multiplier. (At the default step, 1e-4, the whole period's differences give
    // a complex pair of modulus 9.6, the half map's 63.0 against 62.16: half the period is
    // half the growth, and its differences stay linear.)
    CHECK(whole(symmetric.start).status == StepStatus::ok);
    CHECK(((whole(symmetric.start).x_end - symmetric.start.x).array() / whole.scale().array()).abs().maxCoeff() < 1e-5);
    ShootingOptions fine;
    fine.fd_step = 1e-7;
    std::int64_t steps = 0;
    PeriodicOrbit on_whole_map = symmetric;
    on_whole_map.jacobian = map_jacobian(whole, symmetric.start, whole(symmetric.start), fine, steps);
    floquet(on_whole_map, 1);
    PeriodicOrbit on_half_map = symmetric;
    on_half_map.jacobian = map_jacobian(half, symmetric.start, half(symmetric.start), fine, steps);
    floquet(on_half_map, 2);
    CHECK(on_whole_map.max_multiplier == test::approx(on_half_map.max_multiplier).epsilon(1e-3));
    CHECK(on_half_map.max_multiplier == test::approx(symmetric.max_multiplier).epsilon(0.05));
    bool real_above_one = false;
    for (const auto& mu : on_whole_map.multipliers) real_above_one |= mu.real() > 1.01 && mu.imag() == 0;
    CHECK(real_above_one);
    auto asymmetry = [&](const OrbitStart& p) {
        return ((half(p).x_end - p.x).array() / half.scale().array()).abs().maxCoeff();
    };
    OrbitStart p = symmetric.start;
    p.x[1] += 1e-6 * half.scale()[1];
    const double initial = asymmetry(p);
    for (int i = 0; i < 40; ++i) {
        const PeriodResult r = whole(p);
        REQUIRE(r.status == StepStatus::ok);
        p = OrbitStart{r.x_end, r.mem_before_end};
    }
    MESSAGE("departure from symmetry: " << initial << " -> " << asymmetry(p) << " in 40 periods");
    CHECK(asymmetry(p) > 100 * initial);
    FrequencyResponseOptions whole_period = o;
    whole_period.shooting.half_period_symmetry = false;
    const FrequencyResponse on_whole = frequency_response(s, whole_period);
    CHECK(std::isnan(on_whole.symmetry_breaking_Hz));  // the whole period's map cannot tell
}

TEST_CASE("shooting, no force: the orbit is the rest state and zeta is not measurable") {
    RunSpec s = linear_tube();
    test::harmonic_to_edit(s.loads, 0).amplitude_N = 0;
    const FrequencyResponse fr = frequency_response(s, shooting_band(7));
    REQUIRE(fr.status == StepStatus::ok);
    CHECK(fr.peak_amplitude_m == 0.0);
    CHECK(std::isnan(fr.zeta));
    CHECK(fr.zeta_status == "no response (zero amplitude)");
}

TEST_CASE("shooting: config errors name the offending key") {
    nlohmann::json j;
    j["base"] = {{"excitation", {{{"direction", "z"}, {"amplitude_N", 0.6}, {"frequency_Hz", 85.0}}}},
                 {"integration", {{"scheme", "rk4_added_mass"}, {"dt_s", 16e-6}}}};
    j["analyses"] = {{"frequency_response", {{"band_Hz", {80.0, 90.0}}, {"method", "shooting"}}}};
    CHECK_NOTHROW(parse_sweep_config(j, "."));
    nlohmann::json adaptive = j;
    adaptive["base"]["integration"] = {{"scheme", "dopri5_events"}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(adaptive, "."), doctest::Contains("needs a fixed-step scheme"), ConfigError);
    nlohmann::json two = j;
    two["base"]["excitation"].push_back({{"direction", "y"}, {"amplitude_N", 0.1}, {"frequency_Hz", 60.0}});
    CHECK_THROWS_WITH_AS(parse_sweep_config(two, "."), doctest::Contains("the only force"), ConfigError);
    nlohmann::json stray = j;
    stray["analyses"]["frequency_response"]["method"] = "stepped_sine";
    stray["analyses"]["frequency_response"]["shooting"] = {{"newton_tol", 1e-8}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(stray, "."), doctest::Contains("/analyses/frequency_response/shooting"), ConfigError);
    nlohmann::json refine = j;
    refine["analyses"]["frequency_response"]["refine_levels"] = 3;
    CHECK_THROWS_WITH_AS(parse_sweep_config(refine, "."), doctest::Contains("/analyses/frequency_response/refine_levels"), ConfigError);
    nlohmann::json bad = j;
    bad["analyses"]["frequency_response"]["method"] = "harmonic_balance";
    CHECK_THROWS_WITH_AS(parse_sweep_config(bad, "."), doctest::Contains("/analyses/frequency_response/method"), ConfigError);
}
