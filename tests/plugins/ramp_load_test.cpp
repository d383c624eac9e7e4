// "Add a load" (docs/ARCHITECTURE.md) from this file alone: a force growing linearly in time at a
// node, F = rate t. Its class, its reader and its registration line are all here; `run` and
// `sweep` then take `{"type": "test_ramp"}` on any tube model.
#include <doctest/doctest.h>

#include "approx.hpp"

#include "load_reader.hpp"
#include "storage/results_file.hpp"
#include "sweep_in_process.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;

namespace {

class RampLoad final : public Load {
public:
    RampLoad(int direction, double rate_N_per_s, int node) : direction_(direction), rate_(rate_N_per_s), node_(node) {}

    bool periodic() const override { return false; }
    bool acts_in(int direction) const override { return direction == direction_ && rate_ != 0; }
    std::shared_ptr<const Load> reseeded(std::uint64_t) const override { return std::make_shared<RampLoad>(*this); }
    std::unique_ptr<AppliedLoad> apply(const LoadTarget& tube, double) const override {
        const auto ramp = [rate = rate_](double t) { return rate * t; };
        return std::make_unique<AppliedNodalForce<decltype(ramp)>>(ramp, tube.column(node_, direction_));
    }

private:
    int direction_;
    double rate_;
    int node_;
};

Loads read_ramp(ConfigNode& n, const RunSpec& spec) {
    const int nodes = spec.tube->load_nodes().nodes;
    const int direction = n.choice("direction", "z", {"y", "z"}) == "y" ? 0 : 1;
    const double rate = n.number("rate_N_per_s", "N/s", 0.0, any_number());
    const int node = nodes > 1 ? static_cast<int>(n.integer("node", 0, 0, nodes - 1)) : 0;
    n.finish();
    return {std::make_shared<RampLoad>(direction, rate, node)};
}

HXTUBE_REGISTER_LOAD(.name = "test_ramp", .order = 100, .read = read_ramp);

// The 2-DOF tube at rest in a dry hole, pushed slowly (against its 85 Hz) toward the wall.
json ramped(double rate) {
    json j = read_json_file(test::source_path("configs/case1.json"));
    j["support"]["type"] = "dry_circular";
    j["support"]["beta_s_per_m"] = 0.0;
    j["tube"] = {{"damping_N_s_per_m", 20.0}};
    j["initial"] = json::object();
    j["integration"] = {{"scheme", "rk4_added_mass"}, {"dt_s", 2e-6}, {"duration_s", 0.5}};
    j["excitation"] = {{{"type", "test_ramp"}, {"rate_N_per_s", rate}}};
    return j;
}

// The quasi-static contact force at time t: the tube spring k and the contact spring K in
// series beyond the roughness-entry radius e_c, F(t) = k e + K (e - e_c).
double quasi_static_contact_N(const RunSpec& s, double force_N) {
    const double k = test::tube_2dof(s).stiffness_N_per_m, K = s.support.K_N_per_m;
    const double e_c = s.support.clearance_m - s.support.hs() - s.support.hr();
    return force_N <= k * e_c ? 0.0 : K / (k + K) * (force_N - k * e_c);
}

}  // namespace

TEST_CASE("a test-only load (a ramp) runs through run: the contact force follows it quasi-statically") {
    const RunSpec s = parse_run_config(ramped(100.0)).spec;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    // The largest normal force is the last one: 50 N of push at 0.5 s.
    CHECK(r.metrics.max_normal_force_N == test::approx(quasi_static_contact_N(s, 50.0)).epsilon(1e-3));
    // Not periodic: the stepped sine and shooting refuse it.
    CHECK_FALSE(s.loads.front()->periodic());
    json bad = ramped(100.0);
    bad["excitation"][0]["rate"] = 1.0;
    CHECK(test::config_error_path(bad) == "/excitation/0/rate");
}

TEST_CASE("a test-only load runs through sweep: an axis over its own key") {
    json j;
    j["base"] = ramped(0.0);
    j["axes"] = {{{"path", "/excitation/0/rate_N_per_s"}, {"values", {0.0, 60.0, 100.0}}}};
    j["analyses"] = {{"transient", json::object()}};
    const SweepPlan plan = parse_sweep_config(j, ".");
    const std::string out = test::sweep_in_process(plan, "ramp_sweep.h5");
    const Table t = read_table(out, "points");
    const auto& peak = t.numbers[static_cast<std::size_t>(t.index("max_normal_force_N"))];
    REQUIRE(peak.size() == 3);
    const RunSpec s = parse_run_config(ramped(0.0)).spec;
    CHECK(peak[0] == 0.0);  // no push: the tube rests at the centre
    CHECK(peak[1] == test::approx(quasi_static_contact_N(s, 30.0)).epsilon(1e-3));
    CHECK(peak[2] == test::approx(quasi_static_contact_N(s, 50.0)).epsilon(1e-3));
}
