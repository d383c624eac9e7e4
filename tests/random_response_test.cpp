// Random forces and the random_response analysis: the synthesised force has its PSD, a linear
// tube's RMS response is the analytic one within its interval, the intervals are honest over
// many seeds, and Archard's wear follows from the work rate.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <unsupported/Eigen/FFT>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <utility>
#include <vector>

#include "hxtube/analyses/random_response.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "hxtube/loads/modal_random_load.hpp"
#include "hxtube/loads/random_load.hpp"
#include "hxtube/observers/impact_force_distribution.hpp"
#include "hxtube/physics/archard_wear.hpp"
#include "hxtube/tubes/fe_tube_model.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

// A flat band 20-200 Hz of 0.01 N^2/Hz on the 2-DOF tube (85 Hz) with 2 % structural damping,
// in a dry hole whose 5 mm clearance the ~0.1 mm response never reaches: a linear oscillator.
RunSpec linear_tube(std::uint64_t seed) {
    const nlohmann::json j = {
        {"tube", {{"damping_N_s_per_m", 5.15}}},
        {"support", {{"type", "dry_circular"}, {"clearance_m", 0.005}}},
        {"excitation", {{{"type", "random"}, {"direction", "z"}, {"seed", seed},
                         {"psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}}}}}},
        {"integration", {{"dt_s", 2e-4}}}};
    return parse_run_config(j).spec;
}

// sqrt(integral of S |H|^2 df) for the linear tube, by the trapezoid on a fine grid.
double analytic_rms_z(const RunSpec& s) {
    const double m = test::tube_2dof(s).mass_kg, k = test::tube_2dof(s).stiffness_N_per_m, c = test::tube_2dof(s).damping_N_s_per_m;
    double sum = 0;
    const int n = 400000;
    const double f0 = 20, f1 = 200, df = (f1 - f0) / n;
    for (int i = 0; i <= n; ++i) {
        const double w = 2 * std::numbers::pi * (f0 + i * df);
        const double h2 = 1 / ((k - m * w * w) * (k - m * w * w) + c * c * w * w);
        sum += (i == 0 || i == n ? 0.5 : 1.0) * 0.01 * h2 * df;
    }
    return std::sqrt(sum);
}

RandomResponseOptions linear_options(double duration_s) {
    RandomResponseOptions o;
    o.targets = {"rms_displacement_z_m"};
    o.transient_s = 0.5;  // 5 decay times 1 / (zeta omega_n) of the initial rest
    o.batch_s = 0.5;
    o.max_duration_s = duration_s;
    o.target_rel_ci95 = 1e-3;  // never reached: the run uses its whole duration
    return o;
}

}  // namespace

TEST_CASE("force PSD table: log-log between points, zero outside, its integral exact") {
    ForcePsd p{{10.0, 100.0, 1000.0}, {1.0, 0.01, 0.01}};  // f^-2, then flat
    CHECK(p(10.0) == test::approx(1.0));
    CHECK(p(20.0) == test::approx(0.25));
    CHECK(p(500.0) == test::approx(0.01));
    CHECK(p(9.99) == 0.0);
    CHECK(p(1000.01) == 0.0);
    // integral of 100 / f^2 from 10 to 100 is 9, and 0.01 x 900 = 9.
    CHECK(p.variance() == test::approx(18.0).epsilon(1e-12));
}

TEST_CASE("random force: the synthesised PSD (Welch) is the target's within its statistical error") {
    RandomForceSpec spec;
    spec.psd = {{20.0, 60.0, 200.0}, {0.02, 0.05, 0.005}};
    spec.seed = 11;
    const RandomForce f(spec, 200.0);
    REQUIRE(f.period_s() >= 200.0);
    // The interpolant: the samples at the sample times, and continuous between.
    CHECK(f(3 * f.sample_interval_s()) == test::approx(f.samples()[3]).epsilon(1e-12));
    // Welch on the samples (the interpolant between them changes the spectrum by its 0.9997
    // gain only): Hann-windowed segments of 4096 samples, 50 % overlap.
    const std::vector<double>& x = f.samples();
    const std::size_t n = 4096;
    const double fs = 1 / f.sample_interval_s(), df = fs / static_cast<double>(n);
    std::vector<double> psd(n / 2, 0.0), w(n);
    double wsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        w[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
        wsum += w[i] * w[i];
    }
    Eigen::FFT<double> fft;
    int segments = 0;
    for (std::size_t start = 0; start + n <= x.size(); start += n / 2, ++segments) {
        std::vector<double> seg(n);
        for (std::size_t i = 0; i < n; ++i) seg[i] = x[start + i] * w[i];
        std::vector<std::complex<double>> X;
        fft.fwd(X, seg);
        for (std::size_t k = 1; k < n / 2; ++k) psd[k] += 2 * std::norm(X[k]) / (fs * wsum);
    }
    for (double& v : psd) v /= segments;
    // Band means of ~50 bins over ~300 half-overlapping segments: a relative standard error near
    // 1.2 %; 5 % is four of them.
    for (double lo : {25.0, 45.0, 70.0, 110.0, 150.0}) {
        double measured = 0, target = 0;
        for (auto k = static_cast<std::size_t>(lo / df); static_cast<double>(k) * df < lo + 30; ++k) {
            measured += psd[k];
            target += spec.psd(static_cast<double>(k) * df);
        }
        CAPTURE(lo);
        CHECK(measured / target == test::approx(1.0).epsilon(0.05));
    }
    // Outside the band nothing but the window's leakage.
    double outside = 0;
    for (auto k = static_cast<std::size_t>(260 / df); static_cast<double>(k) * df < 400; ++k) outside = std::max(outside, psd[k]);
    CHECK(outside < 1e-4 * 0.005);
    // The variance is the PSD's integral.
    double var = 0;
    for (double v : x) var += v * v;
    CHECK(var / static_cast<double>(x.size()) == test::approx(spec.psd.variance()).epsilon(0.03));
}

TEST_CASE("random force: reproducible from its seed, and each seed its own realisation") {
    RandomForceSpec spec;
    spec.psd = {{20.0, 200.0}, {0.01, 0.01}};
    spec.seed = 5;
    const RandomForce a(spec, 2.0), b(spec, 2.0);
    spec.seed = 6;
    const RandomForce c(spec, 2.0);
    CHECK(a.samples() == b.samples());
    CHECK(a(0.1234567) == b(0.1234567));
    CHECK(a.samples() != c.samples());
    CHECK(derive_seed(5, 0) != derive_seed(5, 1));
    CHECK(derive_seed(5, 1) != derive_seed(6, 0));
}

TEST_CASE("random response, linear tube: the RMS displacement is sqrt(integral S_F |H|^2 df) within its interval") {
    const RunSpec s = linear_tube(3);
    const RandomResponse r = random_response(s, linear_options(100.0));
    REQUIRE(r.status == StepStatus::ok);
    const Estimate& z = r.stats.rms_displacement_z_m;
    const double exact = analytic_rms_z(s);  // 8.358e-5 m
    CAPTURE(z.mean);
    CAPTURE(z.ci95);
    CHECK(std::abs(z.mean - exact) <= z.ci95);
    CHECK(z.ci95 < 0.05 * exact);
    CHECK(r.stats.rms_displacement_y_m.mean == 0.0);  // no force in y
    CHECK(r.stats.impact_rate_per_s.mean == 0.0);
    CHECK(r.simulated_s == test::approx(100.0));
    CHECK(!r.converged);  // a 0.1 % target is out of reach in 100 s
}

// A statistical property of the estimator, not of memory safety: in the plain build only (test::sanitized).
TEST_CASE("random response: the 95 % intervals hold the true RMS for at least 33 of 40 seeds" *
          doctest::skip(test::sanitized())) {
    const double exact = analytic_rms_z(linear_tube(0));
    int inside = 0;
    for (std::uint64_t seed = 100; seed < 140; ++seed) {
        const RandomResponse r = random_response(linear_tube(seed), linear_options(40.0));
        REQUIRE(r.status == StepStatus::ok);
        if (std::abs(r.stats.rms_displacement_z_m.mean - exact) <= r.stats.rms_displacement_z_m.ci95) ++inside;
    }
    CAPTURE(inside);
    CHECK(inside >= 33);
    CHECK(inside <= 40);
}

TEST_CASE("random response: it stops when the target's interval is narrow enough") {
    RandomResponseOptions o = linear_options(200.0);
    o.target_rel_ci95 = 0.05;
    const RandomResponse r = random_response(linear_tube(8), o);
    REQUIRE(r.converged);
    CHECK(r.worst_rel_ci95 <= 0.05);
    // The stopping test is on the statistic reported (the RMS), not on its mean square, whose
    // relative interval is twice as wide: the run stops no later than the RMS allows.
    const Estimate& z = r.stats.rms_displacement_z_m;
    CHECK(r.worst_rel_ci95 == test::approx(z.ci95 / z.mean).epsilon(1e-12));
    CHECK(r.simulated_s < 200.0);
    CHECK(r.batches >= o.min_batches);
}

namespace {

// The wear example's tube rattling in its wet 100 um hole (configs/turbulence_wear.json, flow
// level 4, its integration settings).
RunSpec rattling_tube() {
    const nlohmann::json j = {
        {"tube", {{"damping_N_s_per_m", 2.6}}},
        {"support", {{"clearance_m", 1e-4}}},
        {"excitation", {{{"type", "random"}, {"direction", "yz"}, {"seed", 1}, {"yz_correlation", 0.0},
                         {"psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.08, 0.08}}}}}}},
        {"integration", {{"dt_s", 5e-4}, {"rtol", 1e-6}, {"event_time_tol_s", 1e-7}}}};
    return parse_run_config(j).spec;
}

}  // namespace

// Its statistics are integrals over impacts that the adaptive steps cross in a few samples
// each, where a trapezoid's error would follow the step's square.
TEST_CASE("random response, rattling tube: at rtol 1e-6 its wear work rate and impulse are the converged ones within 1e-3") {
    const RunSpec spec = rattling_tube();
    RandomResponseOptions o;
    o.transient_s = 0.5;
    o.batch_s = 0.5;
    o.max_duration_s = 2.5;
    o.target_rel_ci95 = 1e-12;  // the whole duration, the same realisation for both
    const RandomResponse r = random_response(spec, o);
    RunSpec fine = spec;
    fine.integration.scheme = Scheme::dopri5_events;
    fine.integration.rtol = 1e-9;
    fine.integration.event_time_tol_s = 1e-9;
    const RandomResponse ref = random_response(fine, o);
    REQUIRE(r.status == StepStatus::ok);
    REQUIRE(ref.status == StepStatus::ok);
    REQUIRE(ref.stats.impact_rate_per_s.mean > 10);  // rattling, not resting
    CHECK(r.stats.wear_work_rate_W.mean == test::approx(ref.stats.wear_work_rate_W.mean).epsilon(1e-3));
    CHECK(r.stats.mean_contact_force_N.mean == test::approx(ref.stats.mean_contact_force_N.mean).epsilon(1e-3));
    CHECK(r.stats.rms_displacement_radial_m.mean == test::approx(ref.stats.rms_displacement_radial_m.mean).epsilon(1e-4));
}

TEST_CASE("random response, rattling tube: its counts are the integration's, every impact's start and end a located switch") {
    RandomResponseOptions o;
    o.transient_s = 0.5;
    o.batch_s = 0.5;
    o.max_duration_s = 2.5;
    o.target_rel_ci95 = 1e-12;
    const RandomResponse r = random_response(rattling_tube(), o);
    REQUIRE(r.status == StepStatus::ok);
    const auto impacts = static_cast<std::int64_t>(r.impact_peaks_N.front().size());  // in the batches
    REQUIRE(impacts > 10);
    CHECK(r.events >= 2 * impacts);
    CHECK(r.rejected > 0);  // the error control rejects some trials
    CHECK(r.rejected < r.steps);
    // Every trial is a step's, a rejected one's or a bisection's: six evaluations each.
    CHECK(r.evaluations >= 6 * (r.steps + r.rejected));
}

TEST_CASE("Student's t quantile t(0.975)") {
    CHECK(student_t975(1) == test::approx(12.7062).epsilon(1e-5));
    CHECK(student_t975(2) == test::approx(4.30265).epsilon(1e-5));
    CHECK(student_t975(3) == test::approx(3.18245).epsilon(1e-5));
    CHECK(student_t975(11) == test::approx(2.200985).epsilon(3e-6));
    CHECK(student_t975(9) == test::approx(2.26216).epsilon(1e-5));
    CHECK(student_t975(30) == test::approx(2.042272456).epsilon(1e-7));
    CHECK(student_t975(1e9) == test::approx(1.959963985).epsilon(1e-8));
}

TEST_CASE("Archard wear: a flat scar's volume, and the life it gives") {
    const double R = 7.94e-3, w = 0.0222, d = 1e-5;
    // A shallow segment: (4/3) sqrt(2 R) d^1.5 of area.
    CHECK(flat_scar_volume_m3(R, w, d) == test::approx(w * 4.0 / 3.0 * std::sqrt(2 * R) * std::pow(d, 1.5)).epsilon(1e-3));
    // Half the tube worn away: half the disc.
    CHECK(flat_scar_volume_m3(R, w, R) == test::approx(w * std::numbers::pi * R * R / 2).epsilon(1e-12));
    ArchardWearParams p;  // 20e-15 1/Pa, 1.02 mm wall, 40 %
    const WearLife life = archard_wear(p, 1e-3, R, w);
    CHECK(life.volume_rate_m3_per_s == test::approx(2e-17));
    const double t = flat_scar_volume_m3(R, w, 0.408e-3) / 2e-17;
    CHECK(life.years_to_wall_loss == test::approx(t / (365.25 * 86400)));
    CHECK(life.depth_rate_m_per_s == test::approx(0.408e-3 / t));
    CHECK(std::isinf(archard_wear(p, 0.0, R, w).years_to_wall_loss));
}

TEST_CASE("random excitation config: errors at the offending key") {
    const auto path = test::config_error_path;
    auto random = [](nlohmann::json psd) {
        return nlohmann::json{{"excitation", {{{"type", "random"}, {"psd", psd}}}}};
    };
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}})) == "(none)");
    CHECK(path(random({{"frequency_Hz", {200.0, 20.0}}, {"N2_per_Hz", {0.01, 0.01}}})) == "/excitation/0/psd/frequency_Hz");
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01}}})) == "/excitation/0/psd/N2_per_Hz");
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.0, 0.0}}})) == "/excitation/0/psd/N2_per_Hz");
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {-1.0, 0.01}}})) == "/excitation/0/psd/N2_per_Hz");
    CHECK(path(random({{"frequency_Hz", {1.0, 1e10}}, {"N2_per_Hz", {1e308, 1e308}}})) == "/excitation/0/psd/N2_per_Hz");
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}, {"scale", 0.0}})) == "/excitation/0/psd/scale");
    CHECK(path(random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}, {"extra", 1}})) == "/excitation/0/psd/extra");
    nlohmann::json fe = random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}});
    fe["tube"] = {{"model", "fe"}};
    fe["supports"] = {{{"node", 10}}};
    fe["excitation"][0]["node"] = 5;
    CHECK(path(fe) == "(none)");  // at node 5
    fe["excitation"][0].erase("node");
    CHECK(path(fe) == "/excitation/0/node");
    fe["excitation"][0]["span_m"] = {0.1, 0.3};
    CHECK(path(fe) == "/excitation/0/correlation_length_m");
    fe["excitation"][0]["correlation_length_m"] = 0.05;
    CHECK(path(fe) == "/excitation/0/psd/N2_per_m2_per_Hz");  // a span's PSD is per unit length
    fe["excitation"][0]["psd"] = {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_m2_per_Hz", {1.0, 1.0}}};
    CHECK(path(fe) == "(none)");
    fe["excitation"][0]["span_m"] = {0.3, 0.1};
    CHECK(path(fe) == "/excitation/0/span_m");
    fe["excitation"][0]["span_m"] = {0.101, 0.102};  // between two nodes 30 mm apart
    CHECK(path(fe) == "/excitation/0/span_m");
    nlohmann::json lumped = random({{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}});
    lumped["excitation"][0]["span_m"] = {0.1, 0.3};
    CHECK(path(lumped) == "/excitation/0/span_m");
    // A realisation longer than the sample cap.
    nlohmann::json big = random({{"frequency_Hz", {20.0, 5000.0}}, {"N2_per_Hz", {0.01, 0.01}}});
    big["integration"] = {{"duration_s", 1000.0}};
    CHECK(path(big) == "/integration/duration_s");
}

TEST_CASE("random force, y and z correlated: each has its PSD, and their correlation is yz_correlation at low and high frequencies alike") {
    auto pair = [](double rho) {
        nlohmann::json j{{"integration", {{"duration_s", 200.0}}},
                         {"excitation", {{{"type", "random"}, {"direction", "yz"}, {"seed", 3},
                                          {"psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}}}}}}};
        if (rho != 0) j["excitation"][0]["yz_correlation"] = rho;
        const RunSpec spec = parse_run_config(j).spec;
        const std::vector<RandomForceSpec> f = test::random_force_specs(spec);
        REQUIRE(f.size() == 2);
        return std::pair{RandomForce(f[0], 200.0), RandomForce(f[1], 200.0)};
    };
    // Correlation coefficients of the series and of their first differences (which weigh the
    // band's top as the series weigh its bottom), and each variance against the PSD's 1.8 N^2.
    auto stats = [](const RandomForce& a, const RandomForce& b) {
        const std::vector<double>&x = a.samples(), &y = b.samples();
        double xx = 0, yy = 0, xy = 0, dxx = 0, dyy = 0, dxy = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            xx += x[i] * x[i]; yy += y[i] * y[i]; xy += x[i] * y[i];
            if (i == 0) continue;
            const double dx = x[i] - x[i - 1], dy = y[i] - y[i - 1];
            dxx += dx * dx; dyy += dy * dy; dxy += dx * dy;
        }
        const double n = static_cast<double>(x.size());
        return std::array<double, 4>{xy / std::sqrt(xx * yy), dxy / std::sqrt(dxx * dyy), xx / n, yy / n};
    };
    // About 2 x 180 Hz x 200 s independent samples: a coefficient's standard error ~0.004.
    for (double rho : {0.0, 0.6, -0.6, 1.0}) {
        CAPTURE(rho);
        const auto [y, z] = pair(rho);
        const auto [r, r_diff, var_y, var_z] = stats(y, z);
        CHECK(std::abs(r - rho) < 0.02);
        CHECK(std::abs(r_diff - rho) < 0.02);
        CHECK(var_y == test::approx(1.8).epsilon(0.05));
        CHECK(var_z == test::approx(1.8).epsilon(0.05));
    }
    // Uncorrelated is the forces as before the option: the y force is its own realisation.
    const auto [y0, z0] = pair(0.0);
    const auto [y6, z6] = pair(0.6);
    CHECK(y0.samples() != y6.samples());
    const auto [y1, z1] = pair(1.0);
    CHECK(y1.samples() == z1.samples());  // fully correlated: one force in both directions
    // Only a "yz" entry takes one, within [-1, 1].
    const auto path = test::config_error_path;
    nlohmann::json bad{{"excitation", {{{"type", "random"}, {"direction", "z"}, {"yz_correlation", 0.5},
                                        {"psd", {{"frequency_Hz", {20.0, 200.0}}, {"N2_per_Hz", {0.01, 0.01}}}}}}}};
    CHECK(path(bad) == "/excitation/0/yz_correlation");
    bad["excitation"][0]["direction"] = "yz";
    CHECK(path(bad) == "(none)");
    bad["excitation"][0]["yz_correlation"] = 1.5;
    CHECK(path(bad) == "/excitation/0/yz_correlation");
}

TEST_CASE("span load: its nodal cross-spectra are S l_i l_j exp(-|x_i - x_j| / lambda), the limits those of a rigid and a point-wise load") {
    BeamModel beam;  // 0.6 m, 20 elements: nodes 30 mm apart
    RandomForceSpec f;
    f.psd = {{20.0, 200.0}, {1.0, 1.0}};
    const RandomLoad l = span_load(beam, f, 0.1, 0.4, 0.05);
    REQUIRE(l.nodes.size() == 10);  // x = 0.12 .. 0.39
    CHECK(l.nodes.front() == 4);
    const Eigen::MatrixXd C = l.mix * l.mix.transpose();
    // The first node carries from the span's start to half an element past it, 0.035 m.
    CHECK(C(0, 0) == test::approx(0.035 * 0.035));
    CHECK(C(1, 1) == test::approx(0.03 * 0.03));
    CHECK(C(1, 2) == test::approx(0.03 * 0.03 * std::exp(-0.03 / 0.05)));
    // The tributary lengths add up to the span.
    const RandomLoad rigid = span_load(beam, f, 0.1, 0.4, 1e9);
    const Eigen::MatrixXd Cr = rigid.mix * rigid.mix.transpose();
    CHECK(Cr.sum() == test::approx(0.3 * 0.3).epsilon(1e-9));  // the whole span's force, coherent
    const RandomLoad loose = span_load(beam, f, 0.1, 0.4, 1e-9);
    const Eigen::MatrixXd Cl = loose.mix * loose.mix.transpose();
    CHECK(Cl.sum() == test::approx(Cl.diagonal().sum()).epsilon(1e-12));  // independent nodes
}

TEST_CASE("a random load's modal forces: the interpolant of G xi is G times the processes' interpolants, in either basis") {
    BeamModel beam;
    RandomForceSpec f;
    f.psd = {{20.0, 200.0}, {1.0, 1.0}};
    f.seed = 11;
    const RandomLoad span = span_load(beam, f, 0.1, 0.4, 0.05);  // 10 processes
    const double duration = 0.05;
    const auto processes = span.mix.cols();
    // Fewer modes than processes: the modal series are kept; more: the processes are.
    for (const Eigen::Index modes : {Eigen::Index{3}, Eigen::Index{24}}) {
        CAPTURE(modes);
        const Eigen::MatrixXd gains = Eigen::MatrixXd::Random(modes, processes);
        const ModalRandomLoad load(span, gains, duration);
        std::vector<RandomForce> xi;
        for (Eigen::Index j = 0; j < processes; ++j) xi.emplace_back(f.reseeded(static_cast<std::uint64_t>(j)), duration);
        const double period = xi[0].period_s(), dt = xi[0].sample_interval_s();
        // Between samples, on one, and across the end of the period, where the series wrap.
        for (const double t : {0.0, 0.3 * dt, 0.0123, 17.5 * dt, period - 0.4 * dt, period + 1.7 * dt}) {
            CAPTURE(t);
            Eigen::VectorXd expected = Eigen::VectorXd::Zero(modes);
            for (Eigen::Index j = 0; j < processes; ++j) expected += xi[static_cast<std::size_t>(j)](t) * gains.col(j);
            Eigen::VectorXd got = Eigen::VectorXd::Zero(modes);
            load.add_to(t, got);
            CHECK((got - expected).norm() <= 1e-13 * gains.cwiseAbs().sum());
            CHECK(expected.norm() > 0);
        }
    }
}

TEST_CASE("random response, finite-element tube: the RMS at a support node is the modal sum's") {
    // Case 3's pinned tube with 2 % modal damping, a random force at node 5 in z, a dry support
    // at node 10 whose 3 mm clearance the response never reaches: linear, so the RMS there is
    // sqrt(int S |sum_m phi_m(10) phi_m(5) H_m|^2 df), H_m = 1 / (w_m^2 - w^2 + 2 i zeta w_m w).
    nlohmann::json j = read_json_file(test::source_path("configs/case3.json"));
    j.erase("description");
    j["tube"]["modal_damping"] = 0.02;
    j["tube"]["modes"] = 6;
    j["supports"] = {{{"node", 10}, {"type", "dry_circular"}, {"clearance_m", 3e-3}}};
    j["excitation"] = {{{"type", "random"}, {"node", 5}, {"direction", "z"}, {"seed", 2},
                        {"psd", {{"frequency_Hz", {20.0, 400.0}}, {"N2_per_Hz", {0.05, 0.05}}}}}};
    j["integration"] = {{"dt_s", 1e-4}, {"rtol", 1e-6}};
    j.erase("output");
    const RunSpec s = parse_run_config(j).spec;
    const FeTube tube(s.tube.as<FeTubeModel>()->spec, s.loads, InertiaScheme::exact_added_mass);
    const Eigen::VectorXd w = tube.mode_data().omega_rad_per_s;
    const FeTube::Row6 at = tube.node_rows(10), from = tube.node_rows(5);  // z is row 2
    double var = 0;
    const int n = 200000;
    const double df = 380.0 / n;
    for (int i = 0; i <= n; ++i) {
        const double om = 2 * std::numbers::pi * (20.0 + i * df);
        std::complex<double> h = 0;
        for (Eigen::Index m = 0; m < w.size(); ++m)
            h += at(2, m) * from(2, m) / std::complex<double>(w[m] * w[m] - om * om, 2 * 0.02 * w[m] * om);
        var += (i == 0 || i == n ? 0.5 : 1.0) * 0.05 * std::norm(h) * df;
    }
    RandomResponseOptions o = linear_options(test::sanitized() ? 10.0 : 40.0);
    o.transient_s = 0.5;  // the first mode (about 100 Hz) decays 5 times over in 0.04 s
    const RandomResponse r = random_response(s, o);
    REQUIRE(r.status == StepStatus::ok);
    REQUIRE(r.supports.size() == 1);
    const Estimate& z = r.stats.rms_displacement_z_m;
    CAPTURE(z.mean);
    CAPTURE(z.ci95);
    CAPTURE(std::sqrt(var));
    CHECK(std::abs(z.mean - std::sqrt(var)) <= z.ci95);
    CHECK(r.stats.impact_rate_per_s.mean == 0.0);
}

TEST_CASE("random response, linear tube: the Welch PSD of the displacement is S_F |H|^2 within its statistical error") {
    const RunSpec s = linear_tube(4);
    RandomResponseOptions o = linear_options(100.0);
    o.spectrum = SpectrumOptions{1.0, 1000.0};  // 1 Hz resolution to 500 Hz
    const RandomResponse r = random_response(s, o);
    REQUIRE(r.status == StepStatus::ok);
    REQUIRE(r.spectra.size() == 1);
    const ResponseSpectrum& p = r.spectra.front();
    CHECK(p.resolution_Hz == 1.0);
    CHECK(p.frequency_Hz.size() == 501);
    // 99.5 s of batches in 1 s segments overlapping by half: 198 averages.
    CHECK(p.averages == 198);
    const double m = test::tube_2dof(s).mass_kg, k = test::tube_2dof(s).stiffness_N_per_m, c = test::tube_2dof(s).damping_N_s_per_m;
    auto analytic = [&](double f) {
        const double w = 2 * std::numbers::pi * f;
        return (f >= 20 && f <= 200 ? 0.01 : 0.0) / ((k - m * w * w) * (k - m * w * w) + c * c * w * w);
    };
    // Bands of 10 bins, the resonance's among them: ~200 averages of 10 bins give a relative
    // standard error near 2.2 % (half-overlapping Hann segments are nearly independent); the
    // bands' power is the window's smearing's too, so it is compared as a band integral of
    // the analytic spectrum on a fine grid. 8 % is over three standard errors.
    for (double lo : {30.0, 60.0, 80.0, 85.0, 90.0, 120.0, 170.0}) {
        double measured = 0, exact = 0;
        for (std::size_t i = 0; i < p.frequency_Hz.size(); ++i)
            if (p.frequency_Hz[i] >= lo && p.frequency_Hz[i] < lo + 10) measured += p.psd_z[i] * p.resolution_Hz;
        for (int j = 0; j < 10000; ++j) exact += analytic(lo - 0.5 + (j + 0.5) * 1e-3) * 1e-3;
        CAPTURE(lo);
        CHECK(measured / exact == test::approx(1.0).epsilon(0.08));
    }
    // No force in y: no response there; the integral of the PSD is the variance.
    double y = 0, var = 0;
    for (std::size_t i = 0; i < p.psd_y.size(); ++i) {
        y = std::max(y, p.psd_y[i]);
        var += p.psd_z[i] * p.resolution_Hz;
    }
    CHECK(y == 0.0);
    CHECK(std::sqrt(var) == test::approx(r.stats.rms_displacement_z_m.mean).epsilon(0.02));
}

TEST_CASE("impact force distribution: counts in equal bins to the largest peak, exceedance rates from above") {
    const std::vector<double> peaks{1.0, 9.0, 10.0, 3.5, 5.0, 0.2};
    const std::vector<ImpactForceBin> d = impact_force_distribution(peaks, 2.0, 4);
    REQUIRE(d.size() == 4);
    CHECK(d[0].low_N == 0.0);
    CHECK(d[3].high_N == 10.0);
    CHECK(d[0].count == 2);  // 0.2, 1.0 in [0, 2.5)
    CHECK(d[1].count == 1);  // 3.5
    CHECK(d[2].count == 1);  // 5.0
    CHECK(d[3].count == 2);  // 9, and the largest in the last bin
    CHECK(d[0].exceedance_rate_per_s == 3.0);  // all six over 2 s
    CHECK(d[3].exceedance_rate_per_s == 1.0);
    CHECK(impact_force_distribution({}, 2.0, 4).empty());
}

TEST_CASE("a run's displacement PSD (output.spectrum): its integral is the mean square of the recorded history") {
    RunSpec s = linear_tube(5);
    s.integration.duration_s = 20.0;
    s.metrics_window_start_s = 0.5;
    s.spectrum = SpectrumOptions{0.5, 1000.0};
    s.history_every = 1;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    REQUIRE(r.spectra.size() == 1);
    const ResponseSpectrum& p = r.spectra.front();
    CHECK(p.averages == 77);  // 19.5 s in half-overlapping 0.5 s segments
    double psd_var = 0;
    for (double v : p.psd_z) psd_var += v * p.resolution_Hz;
    // The history's mean square over the window, by the trapezoid on its steps.
    const History& h = *r.history;
    const auto& t = h.column(History::index("t"));
    const auto& z = h.column(History::index("z"));
    double sum = 0, span = 0;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i - 1] >= s.metrics_window_start_s) {
            sum += 0.5 * (z[i] * z[i] + z[i - 1] * z[i - 1]) * (t[i] - t[i - 1]);
            span += t[i] - t[i - 1];
        }
    // Each segment's mean is removed, the window's tails weigh less: a few per cent apart at most.
    CHECK(psd_var == test::approx(sum / span).epsilon(0.05));
}
