// "Add a tube model" (docs/ARCHITECTURE.md) from this file alone: a one-DOF oscillator, the tube
// moving along z only, in the run's loose support. Its model, its reader and its registration
// line are all here; `run` and `sweep` then take `tube.model = "test_one_dof"`.
#include <doctest/doctest.h>

#include "approx.hpp"

#include "hxtube/tubes/system_simulation.hpp"
#include "run/run_job.hpp"
#include "storage/results_file.hpp"
#include "sweep_in_process.hpp"
#include "test_support.hpp"
#include "tube_model_reader.hpp"

using namespace hxtube;
using nlohmann::json;

namespace {

// m z'' + k z = F_z + the support's z force. A System (docs/ARCHITECTURE.md).
class OneDofTube {
public:
    using State = Eigen::Vector2d;  // z, vz
    using Memory = SupportMemory;
    struct Evaluation {
        State dxdt;
        SupportEval support;
        StepStatus status() const { return support.status; }
    };

    OneDofTube(double m, double k, Support s, AppliedLoads loads) : m_(m), k_(k), support_(std::move(s)), loads_(std::move(loads)) {}

    Evaluation evaluate(double t, const State& x, const Memory& mem, double h) const {
        Eigen::Vector2d F = Eigen::Vector2d::Zero();
        const Eigen::Vector2d u(0.0, x[0]), v(0.0, x[1]);
        loads_.add_to(t, {u, v}, F);
        TubeResponse r;
        r.a_free = {0.0, (F[1] - k_ * x[0]) / m_};
        r.mobility(1, 1) = 1 / m_;  // y is held: the support's y force moves nothing
        Evaluation ev;
        ev.support = support_.evaluate({0.0, x[0]}, {0.0, x[1]}, r, mem, h);
        ev.dxdt << x[1], r.a_free[1] + ev.support.F[1] / m_;
        return ev;
    }
    static Memory commit(const Evaluation& ev) { return Support::commit(ev.support, {0.0, ev.dxdt[1]}); }
    // A model forwards accepted states to its loads (those with a past record them).
    StepStatus accept(double t, const State& x) const {
        return loads_.accept(t, {Eigen::Vector2d(0.0, x[0]), Eigen::Vector2d(0.0, x[1])});
    }
    static std::span<const SupportEval> supports(const Evaluation& ev) { return {&ev.support, 1}; }
    static std::span<SupportEval> supports(Evaluation& ev) { return {&ev.support, 1}; }
    static std::span<SupportMemory> supports(Memory& m) { return {&m, 1}; }
    unsigned mode(const Evaluation& ev) const { return support_.mode(ev.support); }
    double wall_error(const Evaluation& ev) const { return support_.wall_error(ev.support); }
    State typical_scale() const {
        const double Cr = support_.params().clearance_m;
        return {Cr, Cr * std::sqrt((k_ + support_.params().K_N_per_m) / m_)};
    }

private:
    double m_, k_;
    Support support_;
    AppliedLoads loads_;
};

class OneDofSimulation final : public SystemSimulation<OneDofTube> {
public:
    using SystemSimulation::SystemSimulation;

private:
    void view(const SampleT& sm, std::span<SupportState> out) override {
        out[0] = {{0.0, sm.x[0]}, {0.0, sm.x[1]}, &sm.ev.support};
    }
};

class OneDofModel final : public LumpedTubeModel {
public:
    double mass_kg = 0.24, stiffness_N_per_m = 69e3;

    std::string name() const override { return "test_one_dof"; }
    std::unique_ptr<TubeSimulation> simulate(const RunSpec& spec) const override {
        OneDofTube sys(mass_kg, stiffness_N_per_m, make_support(spec),
                       AppliedLoads(spec.loads, lumped_load_target(Eigen::Vector2d::Constant(std::sqrt(stiffness_N_per_m / mass_kg))), spec.integration.duration_s));
        return std::make_unique<OneDofSimulation>(std::move(sys), Eigen::Vector2d(spec.initial[1], spec.initial[3]),
                                                  spec.integration, 1);
    }
};

std::shared_ptr<const TubeModel> read_one_dof(ConfigNode& n) {
    OneDofModel m;
    m.mass_kg = n.number("mass_kg", "kg", m.mass_kg, positive());
    m.stiffness_N_per_m = n.number("stiffness_N_per_m", "N/m", m.stiffness_N_per_m, non_negative());
    return std::make_shared<OneDofModel>(m);
}

HXTUBE_REGISTER_TUBE_MODEL(.name = "test_one_dof", .order = 100, .read = read_one_dof);

// Case 1's tube along z only: from the centre at 0.34 m/s toward the wall, in a dry hole.
json along_z(const std::string& model) {
    json j = read_json_file(test::source_path("configs/case1.json"));
    j["tube"] = {{"model", model}};
    j["support"]["type"] = "dry_circular";
    j["initial"] = {{"vz_m_per_s", 0.34}};
    j["integration"] = {{"scheme", "rk4_added_mass"}, {"dt_s", 1e-6}, {"duration_s", 0.02}};
    return j;
}

}  // namespace

TEST_CASE("a test-only tube model (a one-DOF oscillator) runs through run: the 2-DOF tube moving along z alone") {
    const std::string out = test::scratch_in("hxtube_plugins", "one_dof.h5").string();
    const json one = run_job(along_z("test_one_dof"), out, 1e12, true);
    REQUIRE(one["status"] == "ok");
    // The 2-DOF tube started on the z axis with no y force stays on it: the same equations.
    const RunResult two = run_single(parse_run_config(along_z("2dof")).spec);
    REQUIRE(two.ok());
    CHECK(one["contact_count"].get<std::int64_t>() == two.metrics.contact_count);
    CHECK(two.metrics.contact_count >= 2);
    CHECK(one["max_normal_force_N"].get<double>() == test::approx(two.metrics.max_normal_force_N).epsilon(1e-12));
    // A dry hole with no contact damping returns the tube at the speed it came (energy).
    RunSpec s = parse_run_config(along_z("test_one_dof")).spec;
    s.support.beta_s_per_m = 0;
    s.history_every = 1;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    const std::vector<double>& vz = r.history->column(History::index("vz"));
    CHECK(*std::min_element(vz.begin(), vz.end()) == test::approx(-0.34).epsilon(1e-4));
    // Its keys are read strictly, as every model's.
    json bad = along_z("test_one_dof");
    bad["tube"]["mass"] = 1.0;
    CHECK(test::config_error_path(bad) == "/tube/mass");
}

TEST_CASE("a test-only tube model runs through sweep: an axis over its own key") {
    json j;
    j["base"] = along_z("test_one_dof");
    j["axes"] = {{{"path", "/tube/mass_kg"}, {"values", {0.24, 0.96}}}};
    j["analyses"] = {{"transient", json::object()}};
    const SweepPlan plan = parse_sweep_config(j, ".");
    const std::string out = test::sweep_in_process(plan, "one_dof_sweep.h5");
    const Table t = read_table(out, "points");
    const auto peak = t.numbers[static_cast<std::size_t>(t.index("max_normal_force_N"))];
    // Four times the mass at the same speed: twice the momentum into the same contact spring,
    // about twice the peak force (v sqrt(K m) for a stiff contact).
    REQUIRE(peak.size() == 2);
    CHECK(peak[1] / peak[0] == test::approx(2.0).epsilon(0.1));
}
