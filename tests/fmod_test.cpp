// The F_mod refit: the model ratio's limit, the least-squares fit, fit-fmod end to end.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "hxtube/analyses/fmod_fit.hpp"
#include "hxtube/analyses/model_ratio.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;
namespace fs = std::filesystem;

namespace {
RunSpec diametral(double LD) {
    RunSpec s;
    s.initial << 0.0, 0.08e-3, 0.0, 0.0;
    s.loads = test::harmonics({Harmonic{1, 3.0, 0.0, 0.5 * 3.141592653589793}});
    s.support.length_over_diameter = LD;
    s.integration.duration_s = 0.01;
    s.keep_history = false;
    return s;
}
using test::sh;
fs::path fmod_scratch(const std::string& n) {
    const fs::path d = fs::temp_directory_path() / "hxtube_fmod_test";
    fs::create_directories(d);
    return d / n;
}
}  // namespace

TEST_CASE("the short/finite ratio tends to 1 as L/D -> 0, as 1 + O((L/D)^2)") {
    double prev = 1;
    for (double LD : {0.08, 0.04, 0.02, 0.01}) {
        const ModelRatio m = model_ratio(diametral(LD), {});
        REQUIRE(m.status == StepStatus::ok);
        REQUIRE(m.samples > 1000);
        const double err = std::abs(m.mean - 1.0);
        if (LD < 0.08) CHECK(err < 0.3 * prev);
        prev = err;
    }
    CHECK(prev < 1e-4);
}

TEST_CASE("the ratio at L/D = 1 is the paper's 1.45 within 2 %") {
    CHECK(model_ratio(diametral(1.0), {}).mean == test::approx(1.45).epsilon(0.02));
}

TEST_CASE("the model ratio is a time mean: the adaptive scheme's uneven steps give the fixed-step value") {
    RunSpec a = diametral(1.0);
    a.integration.scheme = Scheme::dopri5_events;
    a.integration.dt_s = 1e-5;
    a.integration.rtol = 1e-8;
    RunSpec f = diametral(1.0);
    f.integration.scheme = Scheme::rk4_added_mass;
    f.integration.dt_s = 1e-6;
    const ModelRatio fixed = model_ratio(f, {}), adaptive = model_ratio(a, {});
    REQUIRE(adaptive.status == StepStatus::ok);
    CHECK(adaptive.steps < fixed.steps);
    CHECK(adaptive.mean == test::approx(fixed.mean).epsilon(1e-3));
    CHECK(adaptive.force_weighted == test::approx(fixed.force_weighted).epsilon(1e-3));
}

TEST_CASE("the quadratic fit recovers known coefficients") {
    std::vector<double> x, y, yn;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1e-3);
    for (int i = 0; i <= 20; ++i) {
        x.push_back(0.1 * i);
        y.push_back(1 + 0.05 * x.back() + 0.4 * x.back() * x.back());
        yn.push_back(y.back() + noise(rng));
    }
    const QuadraticFit exact = fit_quadratic(x, y, true);
    CHECK(exact.b == test::approx(0.05).epsilon(1e-10));
    CHECK(exact.c == test::approx(0.4).epsilon(1e-10));
    CHECK(exact.r2 == test::approx(1.0));
    const QuadraticFit noisy = fit_quadratic(x, yn, true);
    CHECK(std::abs(noisy.b - 0.05) < 4 * noisy.se_b);
    CHECK(std::abs(noisy.c - 0.4) < 4 * noisy.se_c);
    CHECK(noisy.se_c > 0);
    const QuadraticFit free = fit_quadratic(x, yn, false);
    CHECK(std::abs(free.a - 1.0) < 4 * free.se_a);
    CHECK(free.max_abs_residual < 5e-3);
    CHECK_THROWS_AS(fit_quadratic({1.0, 1.0, 1.0}, {1.0, 2.0, 3.0}, false), std::invalid_argument);
}

TEST_CASE("fit-fmod end to end: a fragment that run and sweep accept; bad files exit 2") {
    const std::string bin = HXTUBE_BINARY;
    const nlohmann::json sweep = nlohmann::json::parse(R"({
      "base": {"initial": {"z_m": 0.08e-3},
               "excitation": [{"direction": "z", "amplitude_N": 3.0, "frequency_Hz": 0.0, "phase_rad": 1.5707963267948966}],
               "integration": {"duration_s": 0.01}},
      "axes": [{"path": "/support/length_over_diameter", "values": [0.001, 0.5, 1.0, 1.5, 2.0]}],
      "analyses": {"model_ratio": {}}})");
    const std::string cfg = fmod_scratch("ld.json").string(), out = fmod_scratch("ld.h5").string(), frag = fmod_scratch("fmod.json").string();
    std::ofstream(cfg) << sweep.dump();
    REQUIRE(sh(bin + " sweep " + cfg + " --out " + out + " --force -q") == 0);
    const std::string js = fmod_scratch("fit.json").string();
    REQUIRE(sh(bin + " fit-fmod " + out + " --json --write-config " + frag + " > " + js) == 0);
    std::ifstream in(js);
    const nlohmann::json fit = nlohmann::json::parse(in);
    CHECK(1 + fit["b"].get<double>() + fit["c"].get<double>() == test::approx(1.45).epsilon(0.03));
    CHECK(fit["free_intercept"]["a"].get<double>() == test::approx(1.0).epsilon(0.05));
    CHECK(fit.contains("se_b"));
    // The fragment switches the run to the modified short model with these coefficients.
    nlohmann::json doc = nlohmann::json::object();
    merge_fragment(doc, frag);
    const RunConfig rc = parse_run_config(doc);
    CHECK(rc.spec.film.model == FilmModel::short_length_modified);
    CHECK(rc.spec.film.fmod.c == test::approx(fit["c"].get<double>()));
    CHECK(sh(bin + " run " + test::source_path("configs/case1.json") + " --merge " + frag + " -o " +
             fmod_scratch("merged.h5").string() + " --force --json > /dev/null") == 0);
    // Bad inputs: a sweep without the ratio or L/D, and L/D not swept.
    const std::string tr = fmod_scratch("tr.json").string(), trh = fmod_scratch("tr.h5").string();
    std::ofstream(tr) << R"({"base": {"integration": {"duration_s": 0.001}}, "axes": [{"path": "/support/K_N_per_m", "values": [1e7, 2e7]}], "analyses": {"transient": {}}})";
    REQUIRE(sh(bin + " sweep " + tr + " --out " + trh + " --force -q") == 0);
    CHECK(sh(bin + " fit-fmod " + trh + " 2>/dev/null") == 2);
    nlohmann::json one = sweep;
    one["axes"] = {{{"path", "/initial/z_m"}, {"values", {0.05e-3, 0.08e-3, 0.1e-3}}}};
    one["base"]["support"] = {{"length_over_diameter", 1.0}};
    const std::string oc = fmod_scratch("one.json").string(), oh = fmod_scratch("one.h5").string();
    std::ofstream(oc) << one.dump();
    REQUIRE(sh(bin + " sweep " + oc + " --out " + oh + " --force -q") == 0);
    CHECK(sh(bin + " fit-fmod " + oh + " 2>/dev/null") == 2);
}

TEST_CASE("the model_ratio analysis refuses a motion that is not diametral") {
    nlohmann::json j = nlohmann::json::parse(R"({"base": {"initial": {"y_m": 0.05e-3, "z_m": 0.08e-3}},
        "axes": [{"path": "/support/length_over_diameter", "values": [0.5, 1.0]}], "analyses": {"model_ratio": {}}})");
    const std::string cfg = fmod_scratch("bad2d.json").string();
    std::ofstream(cfg) << j.dump();
    CHECK(sh(std::string(HXTUBE_BINARY) + " sweep " + cfg + " --out " + fmod_scratch("bad2d.h5").string() + " --force -q 2>/dev/null") == 2);
    CHECK_FALSE(fs::exists(fmod_scratch("bad2d.h5")));
}
