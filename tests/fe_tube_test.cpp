// The finite-element tube: frequencies against closed forms, M-orthonormal modes, modal
// superposition against direct integration, Case 3.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "hxtube/core/numerics.hpp"
#include "hxtube/loads/harmonic_load.hpp"
#include "hxtube/time/integrate.hpp"
#include "hxtube/time/rk4.hpp"
#include "hxtube/tubes/fe_tube_model.hpp"
#include "run_config.hpp"
#include "storage/results_file.hpp"
#include "test_support.hpp"

using namespace hxtube;
using std::numbers::pi;

namespace {

// A straight tube with x and rx held, y and z held at the ends (pinned) or with the end
// rotations held too (clamped).
BeamModel tube(double length, int elements, bool clamped, bool timoshenko) {
    BeamModel m;
    m.length_m = length;
    m.elements = elements;
    m.shear_deformation = m.rotary_inertia = timoshenko;
    for (int n = 0; n < m.nodes(); ++n) {
        m.constraints.push_back({n, 0});
        m.constraints.push_back({n, 3});
    }
    for (int n : {0, elements}) {
        m.constraints.push_back({n, 1});
        m.constraints.push_back({n, 2});
        if (clamped) {
            m.constraints.push_back({n, 4});
            m.constraints.push_back({n, 5});
        }
    }
    return m;
}

// Bending frequencies of the y plane, ascending.
std::vector<double> y_plane_Hz(const BeamModel& m, int count) {
    const AssembledBeam a = assemble(m);
    const Modes md = natural_modes(m, a, 4 * count);
    std::vector<double> f;
    for (int i = 0; i < md.omega_rad_per_s.size() && static_cast<int>(f.size()) < count; ++i)
        if (md.plane[static_cast<std::size_t>(i)] == 'y') f.push_back(md.omega_rad_per_s[i] / (2 * pi));
    return f;
}

}  // namespace

TEST_CASE("slender tube, 20 elements: first 3 bending frequencies within 0.5 % of Euler-Bernoulli") {
    const BeamModel ss = tube(1.5, 20, false, false), cc = tube(1.5, 20, true, false);
    const TubeSection& s = ss.section;
    const double c = std::sqrt(s.E_Pa * s.I() / s.mass_per_length()) / (2 * pi * 1.5 * 1.5);
    const std::vector<double> fss = y_plane_Hz(ss, 3), fcc = y_plane_Hz(cc, 3);
    const double beta_cc[3] = {4.730041, 7.853205, 10.995608};
    for (int n = 0; n < 3; ++n) {
        CHECK(fss[static_cast<std::size_t>(n)] == test::approx(c * std::pow((n + 1) * pi, 2)).epsilon(0.005));
        CHECK(fcc[static_cast<std::size_t>(n)] == test::approx(c * beta_cc[n] * beta_cc[n]).epsilon(0.005));
    }
}

TEST_CASE("stubby tube: Timoshenko elements within 1 % of the Timoshenko closed form") {
    const double L = 0.08;  // L/D = 5
    const BeamModel m = tube(L, 20, false, true);
    const TubeSection& s = m.section;
    const double EI = s.E_Pa * s.I(), kGA = s.shear_coefficient() * s.G() * s.area();
    const double mA = s.mass_per_length(), rI = s.density_kg_per_m3 * s.I();
    const std::vector<double> f = y_plane_Hz(m, 3);
    for (int n = 1; n <= 3; ++n) {
        // Simply supported: w = W sin kx, psi = P cos kx, the lower root of
        // (kGA k^2 - mA w^2)(EI k^2 + kGA - rI w^2) = (kGA k)^2 in w^2.
        const double k = n * pi / L;
        const double a = mA * rI, b = -(mA * (EI * k * k + kGA) + rI * kGA * k * k), c = kGA * k * k * EI * k * k;
        const double w2 = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
        const double eb = k * k * std::sqrt(EI / mA);
        CHECK(std::sqrt(w2) < 0.95 * eb);  // shear and rotary inertia matter here: 1 % tells them apart
        CHECK(f[static_cast<std::size_t>(n - 1)] == test::approx(std::sqrt(w2) / (2 * pi)).epsilon(0.01));
    }
}

TEST_CASE("mode shapes are orthonormal in the mass matrix and diagonalise the stiffness") {
    const BeamModel m = tube(0.6, 20, false, true);
    const AssembledBeam a = assemble(m);
    const Modes md = natural_modes(m, a, 0);
    Eigen::MatrixXd phi(a.kept.size(), md.omega_rad_per_s.size());
    for (std::size_t i = 0; i < a.kept.size(); ++i) phi.row(static_cast<Eigen::Index>(i)) = md.shape.row(a.kept[i]);
    const Eigen::MatrixXd I = phi.transpose() * a.M * phi;
    const Eigen::MatrixXd W = phi.transpose() * a.K * phi;
    CHECK((I - Eigen::MatrixXd::Identity(I.rows(), I.cols())).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::VectorXd w2 = md.omega_rad_per_s.array().square();
    CHECK((W - Eigen::MatrixXd(w2.asDiagonal())).cwiseAbs().maxCoeff() < 1e-9 * w2.maxCoeff());
    CHECK(a.kept.size() == 80);
}

TEST_CASE("modal superposition with all modes equals direct integration of the full model") {
    // Linear (no loose support): RK4 commutes with the modal transformation, so the two agree
    // to rounding, not just to the step's truncation error.
    FeTubeSpec spec;
    spec.beam = tube(0.6, 10, false, true);
    const AssembledBeam a = assemble(spec.beam);
    spec.modes = static_cast<int>(a.kept.size());
    Harmonic h;
    h.direction = 0;
    h.amplitude_N = 50;
    h.frequency_Hz = 300;
    const FeTube modal(spec, {std::make_shared<HarmonicLoad>(h, 3)}, InertiaScheme::exact_added_mass);
    const double dt = 1e-6;
    const int steps = 2000;
    Trajectory<FeTube> tr = start_trajectory(modal, modal.rest_state(), 0.0);
    advance(modal, Rk4<FeTube>{}, tr, steps, dt, [](const auto&) {});
    const Eigen::VectorXd q = tr.x.head(modal.modes());
    const double y_modal = modal.mode_data().shape.row(6 * 5 + 1).dot(q);

    // Direct: M u'' + K u = F on the kept DOF, RK4 with the same step.
    const Eigen::Index n = static_cast<Eigen::Index>(a.kept.size());
    const Eigen::MatrixXd Minv = Eigen::MatrixXd(a.M).inverse();
    Eigen::Index fdof = -1, odof = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (a.kept[static_cast<std::size_t>(i)] == 6 * 3 + 1) fdof = i;
        if (a.kept[static_cast<std::size_t>(i)] == 6 * 5 + 1) odof = i;
    }
    auto f = [&](double t, const Eigen::VectorXd& x) {
        Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
        F[fdof] = h(t);
        Eigen::VectorXd d(2 * n);
        d << x.tail(n), Minv * (F - a.K * x.head(n));
        return d;
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < steps; ++i) {
        const double t = i * dt;
        const Eigen::VectorXd k1 = f(t, x), k2 = f(t + dt / 2, x + dt / 2 * k1), k3 = f(t + dt / 2, x + dt / 2 * k2),
                              k4 = f(t + dt, x + dt * k3);
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    CHECK(std::abs(x[odof]) > 1e-7);
    CHECK(y_modal == test::approx(x[odof]).epsilon(1e-8));
}

TEST_CASE("Case 3 (configs/case3.json): three significant contacts at the support node") {
    const RunConfig c = parse_run_config(read_json_file(test::source_path("configs/case3.json")));
    REQUIRE(c.spec.tube.as<FeTubeModel>());
    CHECK(assemble(c.spec.tube.as<FeTubeModel>()->spec.beam).kept.size() == 80);
    RunSpec s = c.spec;
    s.keep_history = false;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    REQUIRE(r.support_metrics.size() == 1);
    int significant = 0;
    for (const ImpactRecord& im : r.metrics.impacts) significant += im.peak_force_N > 500.0;
    CHECK(significant == 3);
}

TEST_CASE("fe tube config errors") {
    const auto path = test::config_error_path;
    const nlohmann::json fe = {{"tube", {{"model", "fe"}}}, {"supports", {{{"node", 10}}}}};
    CHECK(path(fe) == "(none)");
    nlohmann::json j = fe;
    j["excitation"] = {{{"direction", "y"}, {"amplitude_N", 1.0}}};
    CHECK(path(j) == "/excitation/0/node");
    j = fe;
    j.erase("supports");
    CHECK(path(j) == "/supports");
    j = fe;
    j["supports"][0]["node"] = 99;
    CHECK(path(j) == "/supports/0/node");
    j = fe;
    j["tube"]["constraints"] = {{{"nodes", "all"}, {"dofs", {"q"}}}};
    CHECK(path(j) == "/tube/constraints/0/dofs");
    CHECK(path({{"supports", {{{"node", 1}}}}}) == "/supports");  // 2-DOF has one support
}

TEST_CASE("multi-span sweep: one /supports row per loose support, with its node, and every support's impacts") {
    nlohmann::json j = read_json_file(test::source_path("configs/multispan.json"));
    j["base"]["integration"]["duration_s"] = 0.03;
    j["base"]["metrics"]["window_start_s"] = 0.0;
    j["axes"][0]["values"] = {0.2e-3, 0.3e-3};
    const auto dir = std::filesystem::temp_directory_path() / "hxtube_fe_test";
    std::filesystem::create_directories(dir);
    const std::string cfg = (dir / "ms.json").string(), out = (dir / "ms.h5").string();
    std::ofstream(cfg) << j.dump();
    REQUIRE(WEXITSTATUS(std::system((std::string(HXTUBE_BINARY) + " sweep " + cfg + " --out " + out + " --force -q").c_str())) == 0);
    const Table t = read_table(out, "supports");
    REQUIRE(t.rows == 6);
    const int node = t.index("node"), wear = t.index("wear_work_rate_W"), contacts = t.index("contact_count");
    CHECK(t.numbers[node][0] == 10);
    CHECK(t.numbers[node][2] == 30);
    // Each row is its own support's: wear work where that support had contacts (which slide
    // under this drive), none where it had none.
    for (std::size_t r = 0; r < t.rows; ++r) {
        CAPTURE(r);
        CHECK((t.numbers[wear][r] > 0) == (t.numbers[contacts][r] > 0));
    }
    // /impacts holds each support's impacts under its index: as many as its contacts.
    const Table im = read_table(out, "impacts");
    const int im_point = im.index("point_id"), im_support = im.index("support_index");
    const int point = t.index("point_id"), support = t.index("support_index");
    double supports_with_impacts = 0;
    for (std::size_t r = 0; r < t.rows; ++r) {
        CAPTURE(r);
        std::size_t n = 0;
        for (std::size_t k = 0; k < im.rows; ++k)
            n += im.numbers[im_point][k] == t.numbers[point][r] && im.numbers[im_support][k] == t.numbers[support][r];
        CHECK(static_cast<double>(n) == t.numbers[contacts][r]);
        supports_with_impacts += t.numbers[support][r] > 0 && n > 0;
    }
    CHECK(supports_with_impacts > 0);  // not support 0's alone
    // Archard wear life per support from its own wear work rate (the default coefficient 2e-14
    // 1/Pa): volume rate K W', and a life only where there is wear.
    const int volume = t.index("wear_volume_rate_m3_per_s"), years = t.index("years_to_wall_loss");
    REQUIRE(volume >= 0);
    for (std::size_t r = 0; r < t.rows; ++r) {
        CHECK(t.numbers[volume][r] == doctest::Approx(20e-15 * t.numbers[wear][r]).epsilon(1e-12));
        CHECK(std::isfinite(t.numbers[years][r]) == (t.numbers[wear][r] > 0));
    }
    const Table pts = read_table(out, "points");
    CHECK(pts.numbers[pts.index("wear_volume_rate_m3_per_s")][0] == t.numbers[volume][0]);  // support 0's
}

TEST_CASE("fe tube: friction on every DOF of the support node dissipates exactly mu_k |Fn| |v_slip|") {
    // Ends pinned and held axially and in torsion, so the interior nodes slide, twist and rock;
    // a dry, elastic support (beta = 0) off the middle. Once the drive stops, the tube's modal
    // energy plus the contact spring's loses only what friction at the contact point's slip
    // velocity takes: a wrong lever arm or sign in any moment would show here.
    FeTubeSpec fe;
    fe.beam = tube(0.6, 20, false, true);
    fe.beam.constraints.clear();
    for (int n : {0, 20})
        for (int d : {0, 1, 2, 3}) fe.beam.constraints.push_back({n, d});
    fe.modes = 30;
    LooseSupport s;
    s.node = 7;
    s.params.wet = false;
    s.params.beta_s_per_m = 0.0;
    fe.supports = {s};
    Harmonic y, z;
    y.direction = 0; y.amplitude_N = 300.0; y.waveform = Harmonic::Waveform::cosine; y.frequency_Hz = 100; y.duration_s = 1e-3;
    z.direction = 1; z.amplitude_N = -600.0; z.frequency_Hz = 400; z.duration_s = 1e-3;
    const FeTube sys(fe, {std::make_shared<HarmonicLoad>(y, 5), std::make_shared<HarmonicLoad>(z, 5)},
                     InertiaScheme::exact_added_mass);
    const auto& w = sys.mode_data().omega_rad_per_s;
    const int nm = sys.modes();
    const double K = s.params.K_N_per_m, t_free = 1.1e-3, dt = 2.5e-7;
    double E_start = 0, E_end = 0, friction_work = 0, last_loss = 0, sliding_time = 0;
    bool have = false;
    integrate_const(sys, Rk4<FeTube>{}, sys.rest_state(), 0.0, 6e-3, dt, [&](const auto& sm) {
        const SupportEval& ev = sm.ev.support[0];
        const auto q = sm.x.head(nm), qd = sm.x.tail(nm);
        const double spring = ev.zone != Zone::fluid ? 0.5 * K * ev.Xw * ev.Xw : 0.0;
        const double E = 0.5 * qd.squaredNorm() + 0.5 * (w.array().square() * q.array().square()).sum() + spring;
        const double loss = ev.zone != Zone::fluid && !ev.stick ? ev.blend * ev.mu_k * std::abs(ev.Fn) * ev.v_slip : 0.0;
        if (sm.t < t_free) return;
        if (!have) { E_start = E; have = true; }
        else friction_work += 0.5 * (loss + last_loss) * dt;
        if (loss > 0) sliding_time += dt;
        E_end = E;
        last_loss = loss;
    });
    REQUIRE(sliding_time > 1e-4);
    CHECK(friction_work > 0.05 * E_start);
    CHECK(E_start - E_end == test::approx(friction_work).epsilon(0.02));
}

TEST_CASE("node histories: a support node's recorded y and z are the support's, flat bars and all") {
    const RunConfig c = parse_run_config(read_json_file(test::source_path("configs/avb_span.json")));
    RunSpec s = c.spec;
    s.integration.duration_s = 0.02;
    s.tube.edit<FeTubeModel>().spec.history_nodes = {10, 30};
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    REQUIRE(r.node_histories.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(r.node_histories[i].node() == s.tube->supports(s)[i].node);
        CHECK(r.node_histories[i].column(2) == r.support_histories[i].column(1));  // y
        CHECK(r.node_histories[i].column(3) == r.support_histories[i].column(2));  // z
    }
    CHECK(r.support_metrics[1].contact_count > 0);  // the flat bars are hit
    nlohmann::json j = read_json_file(test::source_path("configs/case1.json"));
    j["output"]["node_histories"] = {1};
    CHECK_THROWS_AS(parse_run_config(j), ConfigError);
}

TEST_CASE("sparse shift-invert Lanczos gives the dense solver's lowest modes, each in one plane") {
    const BeamModel m = tube(1.5, 160, true, true);
    const AssembledBeam a = assemble(m);
    REQUIRE(static_cast<int>(a.kept.size()) > numerics::kSparseModesAbove);
    const int count = 20;
    const Modes dense = natural_modes(m, a, count, EigenMethod::dense);
    const Modes sparse = natural_modes(m, a, count, EigenMethod::sparse);
    REQUIRE(sparse.omega_rad_per_s.size() == count);
    Eigen::MatrixXd phi(a.kept.size(), count);
    for (std::size_t i = 0; i < a.kept.size(); ++i) phi.row(static_cast<Eigen::Index>(i)) = sparse.shape.row(a.kept[i]);
    // The dense solver's eigenvalues are accurate to about eps x the largest (~1e-7 of the
    // lowest here); each sparse pair is checked by its backward error (near rounding: 1e-12).
    for (int j = 0; j < count; ++j) {
        const double w2 = sparse.omega_rad_per_s[j] * sparse.omega_rad_per_s[j];
        const double scale = (a.K.norm() + w2 * a.M.norm()) * phi.col(j).norm();
        CHECK((a.K * phi.col(j) - w2 * (a.M * phi.col(j))).norm() < 1e-12 * scale);
        CHECK(sparse.omega_rad_per_s[j] == test::approx(dense.omega_rad_per_s[j]).epsilon(1e-6));
    }
    const Eigen::MatrixXd I = phi.transpose() * a.M * phi, W = phi.transpose() * a.K * phi;
    CHECK((I - Eigen::MatrixXd::Identity(count, count)).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::VectorXd w2 = sparse.omega_rad_per_s.array().square();
    CHECK((W - Eigen::MatrixXd(w2.asDiagonal())).cwiseAbs().maxCoeff() < 1e-8 * w2.maxCoeff());
    // Lanczos mixes each bending pair; turned back, every mode lies in one plane as the dense
    // solver's do: the same planes, and none of a pair's motion in the other plane.
    std::string dense_planes(dense.plane.begin(), dense.plane.end()), sparse_planes(sparse.plane.begin(), sparse.plane.end());
    std::sort(dense_planes.begin(), dense_planes.end());
    std::sort(sparse_planes.begin(), sparse_planes.end());
    CHECK(sparse_planes == dense_planes);
    for (int j = 0; j < count; ++j) {
        if (sparse.plane[static_cast<std::size_t>(j)] != 'y' && sparse.plane[static_cast<std::size_t>(j)] != 'z') continue;
        const int other = sparse.plane[static_cast<std::size_t>(j)] == 'y' ? 2 : 1;  // w in the x-z plane, v in x-y
        double off = 0;
        for (int n = 0; n < m.nodes(); ++n) off = std::max(off, std::abs(sparse.shape(6 * n + other, j)));
        CHECK(off < 1e-6 * sparse.shape.col(j).cwiseAbs().maxCoeff());
    }
    // The automatic choice takes the sparse solver here, and the dense one for every mode.
    CHECK(natural_modes(m, a, count).omega_rad_per_s == sparse.omega_rad_per_s);
    CHECK(natural_modes(m, a, 0).omega_rad_per_s.size() == static_cast<Eigen::Index>(a.kept.size()));
}
