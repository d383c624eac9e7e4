// Tubes along a centreline of straight runs and arcs: the thin ring's frequencies in and out of
// its plane converging in the element count, a straight centreline equal to the straight tube,
// a U-tube's modes in two clean families, and an out-of-plane bar that leaves the in-plane
// modes alone (docs/FE_TUBE.md, "Centreline").
#include <doctest/doctest.h>

#include <fstream>

#include <cmath>
#include <numbers>

#include "hxtube/analyses/single_run.hpp"
#include "hxtube/physics/beam_fe.hpp"
#include "hxtube/tubes/fe_tube_model.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;

namespace {

constexpr double kPi = std::numbers::pi;

// The lowest elastic frequencies of each family, in ascending order (rigid modes, at rounding
// level, left out).
std::vector<double> family(const Modes& m, char plane, int count) {
    std::vector<double> out;
    for (Eigen::Index j = 0; j < m.omega_rad_per_s.size() && static_cast<int>(out.size()) < count; ++j)
        if (m.plane[static_cast<std::size_t>(j)] == plane && m.omega_rad_per_s[j] > 1.0) out.push_back(m.omega_rad_per_s[j]);
    return out;
}

BeamModel ring(int elements) {
    BeamModel b;
    b.centreline = {{0.0, 1.0, 360.0}};
    b.closed = true;
    b.elements = elements;
    b.length_m = 2 * kPi;
    b.shear_deformation = false;  // the thin ring's results are Euler-Bernoulli's
    b.rotary_inertia = false;
    // Dry and empty: one mass per length in every direction, as the ring's results assume (a
    // fluid-filled tube's fluids slip along its axis and add mass across it only).
    b.section.internal_fluid_density_kg_per_m3 = 0;
    b.section.external_fluid_density_kg_per_m3 = 0;
    return b;
}

}  // namespace

TEST_CASE("a free thin ring's in-plane and out-of-plane bending frequencies, converging at second order in the elements") {
    // Chords for the arc: the error falls as 1/elements^2 (2.0 to 2.3 measured) down to the thin
    // theory's own, some 1e-5 (reached near 200 elements), so the order is taken before it.
    // omega_n^2 = EI / (m R^4) n^2 (n^2 - 1)^2 / (n^2 + 1) in the plane, and with n^2 + 1 + nu
    // (EI / GJ = 1 + nu for a tube) out of it: the standard thin-ring results.
    const TubeSection s = ring(1).section;
    const double c = s.E_Pa * s.I() / s.mass_per_length();
    auto exact = [&](int n, bool in_plane) {
        const double n2 = n * n;
        return std::sqrt(c * n2 * (n2 - 1) * (n2 - 1) / (n2 + 1 + (in_plane ? 0.0 : s.poisson)));
    };
    double previous[2][2] = {{0, 0}, {0, 0}};
    for (int elements : {24, 48, 96}) {
        CAPTURE(elements);
        const BeamModel b = ring(elements);
        const Modes m = natural_modes(b, assemble(b), 0);
        for (int f = 0; f < 2; ++f) {
            const std::vector<double> w = family(m, f == 0 ? 'i' : 'o', 4);
            REQUIRE(w.size() == 4);
            // Each n a pair (two orientations of the same shape).
            CHECK(w[0] == doctest::Approx(w[1]).epsilon(1e-8));
            for (int n : {2, 3}) {
                const double err = std::abs(w[static_cast<std::size_t>(2 * (n - 2))] / exact(n, f == 0) - 1);
                CAPTURE(n);
                CAPTURE(err);
                CHECK(err < 10.0 / (elements * elements));
                if (previous[f][n - 2] > 0) CHECK(std::log2(previous[f][n - 2] / err) == doctest::Approx(2.1).epsilon(0.15));
                previous[f][n - 2] = err;
            }
        }
    }
}

TEST_CASE("a straight centreline is the straight tube: the same frequencies and the same transient run") {
    json doc = read_json_file(test::source_path("configs/multispan.json"))["base"];
    doc["integration"] = {{"scheme", "rk4_added_mass"}, {"dt_s", 2e-6}, {"duration_s", 0.02}};
    doc["metrics"] = json::object();
    const RunSpec straight = parse_run_config(doc).spec;
    doc["tube"].erase("length_m");
    doc["tube"]["centreline"] = {{{"straight_m", 1.2}}, {{"straight_m", 0.8}}};
    const RunSpec through = parse_run_config(doc).spec;
    const BeamModel& a = straight.tube.as<FeTubeModel>()->spec.beam;
    const BeamModel& b = through.tube.as<FeTubeModel>()->spec.beam;
    CHECK(b.length_m == doctest::Approx(a.length_m).epsilon(1e-15));
    const Modes ma = natural_modes(a, assemble(a), 24), mb = natural_modes(b, assemble(b), 24);
    for (Eigen::Index j = 0; j < 24; ++j) CHECK(mb.omega_rad_per_s[j] == doctest::Approx(ma.omega_rad_per_s[j]).epsilon(1e-9));
    const RunResult ra = run_single(straight), rb = run_single(through);
    REQUIRE(ra.ok());
    REQUIRE(rb.ok());
    for (std::size_t k = 0; k < ra.support_metrics.size(); ++k) {
        CAPTURE(k);
        CHECK(rb.support_metrics[k].contact_count == ra.support_metrics[k].contact_count);
        CHECK(rb.support_metrics[k].max_normal_force_N == doctest::Approx(ra.support_metrics[k].max_normal_force_N).epsilon(1e-6));
    }
}

TEST_CASE("a U-tube's modes split into in-plane and out-of-plane families; an out-of-plane bar leaves the in-plane ones unchanged") {
    BeamModel u;
    u.centreline = {{1.0, 0.0, 0.0}, {0.0, 0.3, 180.0}, {1.0, 0.0, 0.0}};
    u.elements = 80;
    u.length_m = 2.0 + 0.3 * kPi;
    for (int node : {0, 80})
        for (int dof = 0; dof < 6; ++dof) u.constraints.push_back({node, dof, true, 0});  // clamped in the tube sheet
    const AssembledBeam a = assemble(u);
    const Modes m = natural_modes(u, a, 16);
    // The energy of each mode in the other family's DOF: none (the plane is a symmetry).
    for (Eigen::Index j = 0; j < 16; ++j) {
        double in = 0, out = 0;
        for (int node = 0; node < u.nodes(); ++node)
            for (int dof = 0; dof < 6; ++dof) {
                const double v = m.shape(6 * node + dof, j) * m.shape(6 * node + dof, j);
                (dof == 0 || dof == 1 || dof == 5 ? in : out) += v;
            }
        CHECK(std::min(in, out) < 1e-12 * std::max(in, out));  // rounding
        CHECK(m.plane[static_cast<std::size_t>(j)] == (in > out ? 'i' : 'o'));
    }
    // A bar at the bend's apex (node 40) holding z only: a stiff spring on the out-of-plane DOF.
    BeamModel barred = u;
    barred.constraints.push_back({40, 2, false, 1e7});
    const Modes mb = natural_modes(barred, assemble(barred), 16);
    const std::vector<double> i0 = family(m, 'i', 4), i1 = family(mb, 'i', 4), o0 = family(m, 'o', 2), o1 = family(mb, 'o', 2);
    REQUIRE(i0.size() == 4);
    REQUIRE(i1.size() == 4);
    // Unchanged to the eigensolver's rounding (the stiff bar worsens the conditioning).
    for (std::size_t k = 0; k < 4; ++k) CHECK(i1[k] == doctest::Approx(i0[k]).epsilon(1e-8));
    CHECK(o1[0] > 1.5 * o0[0]);  // the first out-of-plane mode swings the apex: the bar stiffens it
}

TEST_CASE("a support frame turned with the tube: the same tube along another heading gives the same run, support by support") {
    // Clamped at both ends (every DOF: a constraint set that turns with the tube), three loose
    // supports and harmonic forces in the nodes' own y and z.
    json doc = read_json_file(test::source_path("configs/multispan.json"))["base"];
    doc["tube"].erase("length_m");
    doc["tube"]["constraints"] = {{{"nodes", {0, 40}}, {"dofs", {"x", "y", "z", "rx", "ry", "rz"}}}};
    doc["tube"]["centreline"] = {{{"straight_m", 2.0}}};
    // 24 modes would cut a pair of equal frequency (the 24th and 25th, one in each plane), whose
    // kept one is in the solver's arbitrary direction: the tube keeps the pair whole.
    doc["tube"]["modes"] = 24;
    doc["integration"] = {{"scheme", "rk4_added_mass"}, {"dt_s", 2e-6}, {"duration_s", 0.03}};
    doc["metrics"] = json::object();
    const RunResult along_x = run_single(parse_run_config(doc).spec);
    doc["tube"]["heading_deg"] = 30.0;
    const RunResult turned = run_single(parse_run_config(doc).spec);
    REQUIRE(along_x.ok());
    REQUIRE(turned.ok());
    REQUIRE(along_x.support_metrics.size() == 3);
    REQUIRE(along_x.modes);
    CHECK(along_x.modes->omega_rad_per_s.size() == 25);
    for (std::size_t k = 0; k < 3; ++k) {
        CAPTURE(k);
        CHECK(turned.support_metrics[k].contact_count == along_x.support_metrics[k].contact_count);
        CHECK(turned.support_metrics[k].max_normal_force_N ==
              doctest::Approx(along_x.support_metrics[k].max_normal_force_N).epsilon(1e-6));
        CHECK(turned.support_metrics[k].wear_work_rate_W == doctest::Approx(along_x.support_metrics[k].wear_work_rate_W).epsilon(1e-6));
    }
}

TEST_CASE("a fluid profile along the tube: each element's mass is its zone's, and the screen's mass is their integral") {
    json doc = {{"tube", {{"model", "fe"}, {"length_m", 2.0}, {"elements", 40},
                          {"constraints", {{{"nodes", {0, 40}}, {"dofs", {"x", "y", "z", "rx", "ry", "rz"}}}}},
                          {"section_zones", {{{"from_m", 1.0}, {"to_m", 2.0}, {"internal_fluid_density_kg_per_m3", 100.0},
                                              {"external_fluid_density_kg_per_m3", 300.0}}}}}},
                {"supports", {{{"node", 20}}}},
                {"flow", {{"gap_velocity_m_per_s", 1.0}, {"density_kg_per_m3", 1000.0}, {"connors_K", 3.0}}}};
    const RunSpec spec = parse_run_config(doc).spec;
    const BeamModel& b = spec.tube.as<FeTubeModel>()->spec.beam;
    TubeSection light = b.section;
    light.internal_fluid_density_kg_per_m3 = 100.0;
    light.external_fluid_density_kg_per_m3 = 300.0;
    const double expected = b.section.mass_per_length() * 1.0 + light.mass_per_length() * 1.0;
    // A rigid translation in y of the free tube: its kinetic energy's mass is the tube's.
    BeamModel free = b;
    free.constraints.clear();
    const AssembledBeam a = assemble(free);
    Eigen::VectorXd ones_y = Eigen::VectorXd::Zero(a.M.rows());
    for (std::size_t i = 0; i < a.kept.size(); ++i)
        if (a.kept[i] % 6 == 1) ones_y[static_cast<Eigen::Index>(i)] = 1.0;
    CHECK(ones_y.dot(a.M * ones_y) == doctest::Approx(expected).epsilon(1e-12));
    // The screen's m_0 is the length average.
    const std::optional<LinearModes> lm = spec.tube->linear_modes(spec, {.count = 4, .pin_supports = false});
    REQUIRE(lm);
    CHECK(lm->mass_per_length_kg_per_m == doctest::Approx(expected / 2.0).epsilon(1e-12));
}

TEST_CASE("hxtube modes on the shipped U-tube sweep: its base's tube, the supports pinned, the nodes and both families") {
    const std::string out = test::scratch_in("hxtube_centreline_test", "u_modes.json").string();
    REQUIRE(test::sh(test::binary() + " modes " + test::source_path("configs/u_tube.json") + " --supports pinned --json > " + out) == 0);
    const json m = read_json_file(out);
    CHECK(m["nodes_m"].size() == 105);
    // The last node is back beside the first, 0.8 m across the bend.
    CHECK(m["nodes_m"][104][1].get<double>() == doctest::Approx(0.8).epsilon(1e-9));
    int in = 0, out_of = 0;
    for (const json& mode : m["modes"]) (mode["plane"] == "i" ? in : out_of) += 1;
    CHECK(in > 5);
    CHECK(out_of > 5);
    // Pinned supports: the lowest mode is a span's between them, not the free tube's swing.
    CHECK(m["modes"][0]["frequency_Hz"].get<double>() > 40.0);
    // The same sweep with its base in a base_config file gives the same modes.
    json sweep = read_json_file(test::source_path("configs/u_tube.json"));
    std::ofstream(test::scratch_in("hxtube_centreline_test", "u_base.json")) << sweep["base"].dump();
    sweep.erase("base");
    sweep["base_config"] = "u_base.json";
    const std::string cfg = test::scratch_in("hxtube_centreline_test", "u_by_file.json").string(), again = out + ".again";
    std::ofstream(cfg) << sweep.dump();
    REQUIRE(test::sh(test::binary() + " modes " + cfg + " --supports pinned --json > " + again) == 0);
    CHECK(read_json_file(again)["modes"] == m["modes"]);
}
