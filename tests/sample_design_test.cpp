// Sampling designs: the inverse normal CDF to rounding, Latin hypercube stratification, each
// distribution's law and bounds, the design from the seed alone, and config errors at the key.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "config_reader.hpp"
#include "run/sample_design.hpp"
#include "run/sweep_config.hpp"

using namespace hxtube;
using nlohmann::json;

namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

json lhs_sweep(const json& axes, std::int64_t samples = 20) {
    return {{"base", json::parse(R"({"initial": {"y_m": 0.1e-3, "vz_m_per_s": 0.1}, "integration": {"duration_s": 2e-4}})")},
            {"combine", "latin_hypercube"}, {"samples", samples}, {"seed", 7}, {"axes", axes},
            {"analyses", {{"transient", json::object()}}}};
}

}  // namespace

TEST_CASE("inverse normal CDF: Phi(Phi^-1(p)) = p to rounding, from the far tails to the centre") {
    CHECK(inverse_normal_cdf(0.5) == 0.0);
    CHECK(inverse_normal_cdf(0.975) == test::approx(1.959963984540054).epsilon(1e-15));
    CHECK(inverse_normal_cdf(0.001) == test::approx(-3.090232306167814).epsilon(1e-15));
    for (double p : {1e-300, 1e-100, 1e-20, 1e-8, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97575, 0.999, 1 - 1e-12}) {
        const double x = inverse_normal_cdf(p);
        // Relative in the smaller tail probability (what the CDF resolves).
        const double tail = std::min(p, 1 - p);
        CHECK(std::abs(normal_cdf(x) - p) <= 1e-14 * tail + 1e-17);
        if (tail >= 1e-8) CHECK(std::abs(inverse_normal_cdf(1 - p) + x) <= 1e-9 * std::abs(x));  // 1 - p exact enough
    }
}

TEST_CASE("Latin hypercube: one sample in each of n strata of every parameter; Monte Carlo: not so") {
    const std::vector<Distribution> d{{"uniform", 0.0, 1.0}, {"uniform", 10.0, 20.0}};
    for (std::int64_t n : {1, 7, 50}) {
        const auto cols = sample_design(SampleMethod::latin_hypercube, n, 3, d);
        REQUIRE(cols.size() == 2);
        for (std::size_t j = 0; j < 2; ++j) {
            std::vector<int> hits(static_cast<std::size_t>(n), 0);
            for (double x : cols[j]) {
                const double u = (x - d[j].low) / (d[j].high - d[j].low);
                REQUIRE(u > 0);
                REQUIRE(u < 1);
                ++hits[static_cast<std::size_t>(u * static_cast<double>(n))];
            }
            CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
        }
        if (n == 50) CHECK(cols[0] != cols[1]);  // each parameter its own order
    }
    // 50 Monte Carlo draws leave some strata empty (all filled: probability 50!/50^50 ~ 3e-21).
    const auto mc = sample_design(SampleMethod::monte_carlo, 50, 3, d);
    std::vector<int> hits(50, 0);
    for (double x : mc[0]) ++hits[static_cast<std::size_t>(x * 50)];
    CHECK(std::count(hits.begin(), hits.end(), 0) > 0);
}

TEST_CASE("each distribution: its law, within its bounds, from the seed alone") {
    Distribution normal{"normal", 0.1, 0.8};
    normal.mean = 0.4;
    normal.std = 0.1;
    Distribution lognormal{"lognormal", 0.3e-3, 3e-3};
    lognormal.median = 1e-3;
    lognormal.sigma_log = 0.3;
    Distribution wide{"normal", -INFINITY, INFINITY};
    wide.mean = 5;
    wide.std = 2;
    const std::vector<Distribution> d{{"uniform", 2.0, 4.0}, {"log_uniform", 1e6, 1e8}, normal, lognormal, wide};
    const std::int64_t n = 20000;
    const auto c = sample_design(SampleMethod::monte_carlo, n, 11, d);
    const double se = 1 / std::sqrt(static_cast<double>(n));  // in units of the standard deviation
    CHECK(mean(c[0]) == test::approx(3.0).epsilon(4 * se * (2 / std::sqrt(12.0)) / 3.0));
    std::vector<double> logs;
    for (double x : c[1]) logs.push_back(std::log10(x));
    CHECK(mean(logs) == test::approx(7.0).epsilon(4 * se * (2 / std::sqrt(12.0)) / 7.0));
    for (std::size_t j = 0; j < 4; ++j)
        for (double x : c[j]) {
            REQUIRE(x >= d[j].low);
            REQUIRE(x <= d[j].high);
        }
    // The truncated normal is symmetric about its mean (the bounds are not: 3 sigma below, 4 above).
    CHECK(mean(c[2]) == test::approx(0.4).epsilon(0.01));
    std::vector<double> sorted = c[3];
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted[sorted.size() / 2] == test::approx(1e-3).epsilon(0.02));  // the median
    double var = 0;
    for (double x : c[4]) var += (x - mean(c[4])) * (x - mean(c[4]));
    CHECK(mean(c[4]) == test::approx(5.0).epsilon(4 * se * 2 / 5));
    CHECK(std::sqrt(var / static_cast<double>(n)) == test::approx(2.0).epsilon(0.03));
    CHECK(sample_design(SampleMethod::monte_carlo, n, 11, d) == c);
    CHECK(sample_design(SampleMethod::monte_carlo, n, 12, d) != c);
}

TEST_CASE("a sampling sweep: its points the design's, columns first; errors at the key") {
    const json axes = json::parse(R"([
        {"path": "/support/clearance_m", "distribution": "uniform", "low": 0.15e-3, "high": 0.3e-3},
        {"path": "/support/K_N_per_m", "distribution": "log_uniform", "low": 1e6, "high": 1e8, "name": "K"}])");
    const SweepPlan plan = parse_sweep_config(lhs_sweep(axes), ".");
    REQUIRE(plan.points.size() == 20);
    const auto design = sample_design(SampleMethod::latin_hypercube, 20, 7,
                                      {{"uniform", 0.15e-3, 0.3e-3}, {"log_uniform", 1e6, 1e8}});
    for (std::size_t i = 0; i < 20; ++i) {
        const SweepPoint p = plan.points[i];
        CHECK(p.params[0] == design[0][i]);
        CHECK(p.params[1] == design[1][i]);
        CHECK(p.spec.support.clearance_m == design[0][i]);
    }
    CHECK(plan.params[1].name == "K");
    CHECK(plan.params[1].unit == "N/m");
    auto error_at = [&](const json& doc) {
        try {
            parse_sweep_config(doc, ".");
        } catch (const ConfigError& e) {
            return e.path();
        }
        return std::string("accepted");
    };
    json no_samples = lhs_sweep(axes);
    no_samples.erase("samples");
    CHECK(error_at(no_samples) == "/samples");
    json listed = lhs_sweep(axes);
    listed["axes"][0]["values"] = {1e-4};
    CHECK(error_at(listed) == "/axes/0/values");
    json inverted = lhs_sweep(axes);
    inverted["axes"][1]["high"] = 1e5;
    CHECK(error_at(inverted) == "/axes/1/high");
    json no_std = lhs_sweep(json::parse(R"([{"path": "/support/clearance_m", "distribution": "normal", "mean": 2e-4}])"));
    CHECK(error_at(no_std) == "/axes/0/std");
    json no_axes = lhs_sweep(json::array());
    CHECK(error_at(no_axes) == "/axes");
    json grid = lhs_sweep(json::parse(R"([{"path": "/support/clearance_m", "values": [2e-4]}])"));
    grid["combine"] = "grid";
    CHECK(error_at(grid) == "/samples");  // a grid has no samples
    grid.erase("samples");
    grid.erase("seed");
    CHECK(error_at(grid) == "accepted");
}
