// The extension seams of docs/ARCHITECTURE.md, each exercised from this file alone: a test-only
// analysis and a test-only metric column, registered here, appear in the config parser, the
// /points table with their units, the journal round trip and the run summary, without any
// other file knowing them.
#include <doctest/doctest.h>

#include "approx.hpp"

#include "config_reader.hpp"
#include "metric_columns.hpp"
#include "run_output.hpp"
#include "storage/results_file.hpp"
#include "sweep_in_process.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;

namespace {

// A per-point metric: the largest impulse of any one impact.
const bool metric_registered = register_impact_metric_column(float_column<ImpactMetrics>(
    "test_max_impulse_N_s", "N s", "largest impulse of one impact (a test-only column)", [](const ImpactMetrics& m) {
        double best = m.impacts.empty() ? NAN : 0.0;
        for (const ImpactRecord& im : m.impacts) best = std::max(best, im.impulse_N_s);
        return best;
    }));

// An analysis: the 2-DOF tube's mechanical energy at the start, 1/2 m |v|^2 + 1/2 k |x|^2.
class StartEnergy final : public Analysis {
public:
    explicit StartEnergy(double scale) : scale_(scale) {}
    std::string name() const override { return "test_start_energy"; }
    std::string description() const override { return "mechanical energy of the start (a test-only analysis)"; }
    std::vector<ColumnGroup> column_groups() const override {
        return {{"test_start_energy", "", {{"start_energy_J", "float64", "J", "1/2 m |v0|^2 + 1/2 k |x0|^2, times scale"}}}};
    }
    void validate(const SweepPoint& p) const override {
        require(p, "/analyses/test_start_energy", {.two_dof = true});
    }
    void run(const SweepPoint& p, PointOutput& out) const override {
        const Eigen::Vector4d& x = p.spec.initial;
        const double e = 0.5 * test::tube_2dof(p.spec).mass_kg * x.tail<2>().squaredNorm() +
                         0.5 * test::tube_2dof(p.spec).stiffness_N_per_m * x.head<2>().squaredNorm();
        out.row["start_energy_J"] = cell(scale_ * e);
    }

private:
    double scale_;
};

HXTUBE_REGISTER_ANALYSIS("test_start_energy", 100, [](ConfigNode& n, const json&) -> std::unique_ptr<Analysis> {
    return std::make_unique<StartEnergy>(n.number("scale", "1", 1.0, positive()));
});

json case1_sweep() {
    json j;
    j["base"] = read_json_file(test::source_path("configs/case1.json"));
    j["base"]["integration"]["duration_s"] = 0.01;
    j["axes"] = {{{"path", "/initial/vz_m_per_s"}, {"values", {0.34, 0.0}}}};
    return j;
}

}  // namespace

TEST_CASE("a test-only analysis registered in its own file runs end to end") {
    REQUIRE(metric_registered);
    json j = case1_sweep();
    j["analyses"] = {{"test_start_energy", {{"scale", 2.0}}}, {"transient", json::object()}};
    const SweepPlan plan = parse_sweep_config(j, ".");
    REQUIRE(plan.analysis_names() == std::vector<std::string>{"transient", "test_start_energy"});
    const std::string out = test::sweep_in_process(plan, "seams.h5");
    const Table t = read_table(out, "points");
    const int c = t.index("start_energy_J");
    REQUIRE(c >= 0);
    CHECK(t.columns[static_cast<std::size_t>(c)].unit == "J");
    // Case 1: m = 0.24 kg, k = 69 kN/m, y0 = 0.17 mm, vz0 = 0.34 m/s (and 0 in the second point).
    CHECK(t.numbers[static_cast<std::size_t>(c)][0] == test::approx(2 * (0.5 * 0.24 * 0.34 * 0.34 + 0.5 * 69e3 * 0.17e-3 * 0.17e-3)));
    CHECK(t.numbers[static_cast<std::size_t>(c)][1] == test::approx(2 * 0.5 * 69e3 * 0.17e-3 * 0.17e-3));
    // The test-only metric in the transient analysis' columns, and consistent with /impacts:
    // no impact carries more than its peak force times its duration.
    const int m = t.index("test_max_impulse_N_s");
    REQUIRE(m >= 0);
    CHECK(t.columns[static_cast<std::size_t>(m)].unit == "N s");
    const Table im = read_table(out, "impacts");
    double most = 0;
    for (std::size_t r = 0; r < im.rows; ++r)
        if (im.numbers[0][r] == 0) {
            most = std::max(most, im.numbers[static_cast<std::size_t>(im.index("impulse_N_s"))][r]);
            CHECK(im.numbers[static_cast<std::size_t>(im.index("impulse_N_s"))][r] <=
                  im.numbers[static_cast<std::size_t>(im.index("peak_force_N"))][r] *
                      im.numbers[static_cast<std::size_t>(im.index("duration_s"))][r]);
        }
    CHECK(most > 0);
    CHECK(t.numbers[static_cast<std::size_t>(m)][0] == most);
    // Its options are read strictly like every other key.
    j["analyses"]["test_start_energy"] = {{"scael", 2.0}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(j, "."), doctest::Contains("/analyses/test_start_energy/scael"), ConfigError);
}

TEST_CASE("a test-only metric column reaches the run summary") {
    RunSpec spec = test::case1();
    spec.integration.duration_s = 0.01;
    const json s = run_summary(run_single(spec), spec);
    REQUIRE(s.contains("test_max_impulse_N_s"));
    CHECK(s["test_max_impulse_N_s"].get<double>() > 0);
}
