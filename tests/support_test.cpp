// Zones, transitions and friction on the whole 2-DOF tube.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "config_reader.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "hxtube/core/numerics.hpp"
#include "hxtube/physics/support_geometry.hpp"
#include "hxtube/time/ark_imex.hpp"
#include "hxtube/time/integrate.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

struct Trace {
    std::vector<double> t, Fn, Ft, E;
    std::vector<int> zone;
    std::vector<bool> stick;
    std::vector<double> vt;
};

Trace trace(const RunSpec& spec) {
    const Tube2Dof sys = make_tube_2dof(spec);
    Trace tr;
    const double m = test::tube_2dof(spec).mass_kg, k = test::tube_2dof(spec).stiffness_N_per_m, K = spec.support.K_N_per_m;
    auto obs = [&](const auto& s) {
        tr.t.push_back(s.t);
        tr.Fn.push_back(s.ev.support.Fn);
        tr.Ft.push_back(s.ev.support.Ft);
        tr.zone.push_back(static_cast<int>(s.ev.support.zone));
        tr.stick.push_back(s.ev.support.stick);
        tr.vt.push_back(s.ev.support.vt);
        const double Xc = s.ev.support.zone == Zone::fluid ? 0.0 : std::max(s.ev.support.Xw, 0.0);
        tr.E.push_back(0.5 * m * s.x.template tail<2>().squaredNorm() + 0.5 * k * s.x.template head<2>().squaredNorm() +
                       0.5 * K * Xc * Xc);
    };
    const IntegrateResult res = integrate_run(sys, spec.initial, spec.integration, obs);
    REQUIRE(res.status == StepStatus::ok);
    return tr;
}

// Largest force change over one step at a fluid -> contact entry.
double entry_jump(const Trace& tr, const std::vector<double>& F) {
    double jump = 0;
    for (std::size_t i = 1; i < tr.zone.size(); ++i)
        if (tr.zone[i - 1] == 0 && tr.zone[i] != 0) jump = std::max(jump, std::abs(F[i] - F[i - 1]));
    return jump;
}

}  // namespace

TEST_CASE("contact entry: K Xw is continuous; the only jump is the arrested squeeze rate") {
    // With a purely viscous film and no contact damping the normal force is continuous: its
    // change over the entry step shrinks with the step.
    RunSpec s = test::case1(1e-6);
    s.fluid.density_kg_per_m3 = 0;
    s.support.beta_s_per_m = 0;
    RunSpec fine = s;
    fine.integration.dt_s = 2.5e-7;
    const Trace a = trace(s), b = trace(fine);
    const double ja = entry_jump(a, a.Fn), jb = entry_jump(b, b.Fn);
    MESSAGE("viscous film, beta = 0: Fn change over the entry step " << ja << " N (dt=1e-6), " << jb << " N (dt=2.5e-7)");
    CHECK(ja > 0);
    CHECK(jb < 0.4 * ja);
    // With the paper's beta the Hunt-Crossley term sees the wall rate jump from the film's to
    // the tube's as the asperities arrest the squeeze: a finite jump, small against the peak.
    const Trace c = trace(test::case1(2.5e-7));
    double peak = 0;
    for (double F : c.Fn) peak = std::max(peak, -F);
    const double jn = entry_jump(c, c.Fn), jt = entry_jump(c, c.Ft);
    MESSAGE("paper parameters: entry jumps Fn " << jn << " N, Ft " << jt << " N, peak Fn " << peak << " N");
    CHECK(jn < 0.02 * peak);
    CHECK(jt < 0.02 * peak);
}

TEST_CASE("tangential force: continuous by default, the paper's frozen film jumps at h = hs") {
    RunSpec cont = test::case1(2.5e-7), frozen = cont;
    frozen.support.contact_tangential_film = ContactTangentialFilm::paper_frozen;
    auto full_entry_jump = [](const Trace& tr) {
        double j = 0;
        for (std::size_t i = 1; i < tr.zone.size(); ++i)
            if ((tr.zone[i - 1] == 2) != (tr.zone[i] == 2)) j = std::max(j, std::abs(tr.Ft[i] - tr.Ft[i - 1]));
        return j;
    };
    const double jc = full_entry_jump(trace(cont)), jf = full_entry_jump(trace(frozen));
    MESSAGE("Ft jump crossing h = hs: continuous " << jc << " N, paper_frozen " << jf << " N");
    CHECK(jf > 5 * jc);
}

TEST_CASE("with no fluid, no contact damping and no friction, tube plus contact spring conserve energy") {
    RunSpec s = test::case1(1e-6);
    s.fluid.density_kg_per_m3 = 0;
    s.fluid.viscosity_Pa_s = 0;
    s.support.beta_s_per_m = 0;
    s.support.friction.mu0 = 0;
    const Trace tr = trace(s);
    double drift = 0;
    for (double E : tr.E) drift = std::max(drift, std::abs(E - tr.E.front()) / tr.E.front());
    bool contacted = false;
    for (int z : tr.zone) contacted = contacted || z != 0;
    CHECK(contacted);
    MESSAGE("relative energy drift over 20 ms: " << drift);
    CHECK(drift < 1e-6);  // the bound stated in docs/SCHEMES.md
}

TEST_CASE("stick-slip: a tangential pull below mu_s |Fn| sticks, above it slides") {
    // Tube pressed on the wall at +y by 100 N with no spring, pulled along z.
    auto pressed = [](double pull) {
        RunSpec s;
        test::tube_2dof(s).stiffness_N_per_m = 0;
        s.fluid = {0.0, 0.0};
        // Start at the static balance, in full contact (p = 1).
        s.initial << s.support.clearance_m - s.support.hs() - s.support.hr() + 100.0 / s.support.K_N_per_m, 0, 0, 0;
        s.loads = test::harmonics({Harmonic{0, 100.0, 0.0, 0.5 * 3.141592653589793, Harmonic::Waveform::sine},
                                  Harmonic{1, pull, 0.0, 0.5 * 3.141592653589793, Harmonic::Waveform::sine}});
        s.integration.duration_s = 5e-3;
        s.integration.dt_s = 1e-6;
        return s;
    };
    SUBCASE("below the limit") {
        const Trace tr = trace(pressed(10.0));
        CHECK(tr.stick.back());
        for (double v : tr.vt) CHECK(std::abs(v) < 1e-4);
    }
    SUBCASE("above the limit") {
        // It slides (and, with no spring, comes to rest where the load is normal to the wall).
        RunSpec s = pressed(80.0);
        const Trace tr = trace(s);
        double vmax = 0;
        for (std::size_t i = 0; i < tr.vt.size(); ++i) {
            vmax = std::max(vmax, std::abs(tr.vt[i]));
            // Sliding friction is Coulomb with the plateau coefficient (grazing onset).
            if (!tr.stick[i] && std::abs(tr.vt[i]) > 1e-3)
                CHECK(std::abs(tr.Ft[i]) == test::approx(0.4 * std::abs(tr.Fn[i])).epsilon(1e-9));
        }
        CHECK(vmax > 1e-2);
    }
}

TEST_CASE("flat bars: contact only along their normal, and the same physics for any bar angle") {
    RunSpec spec = test::case1();
    spec.support.geometry = SupportGeometry::flat_bar;
    spec.support.wet = false;
    spec.integration.duration_s = 0.01;
    SUBCASE("motion along the bars never touches them") {
        spec.initial << 0.0, 0.15e-3, 0.0, 1.0;  // 1.9 mm amplitude along Z, bars normal to Y
        const Trace tr = trace(spec);
        for (std::size_t i = 0; i < tr.t.size(); ++i) {
            CHECK(tr.zone[i] == 0);
            CHECK(tr.Fn[i] == 0.0);
        }
    }
    SUBCASE("rotating bars and motion together changes nothing but rounding") {
        spec.initial << 0.0, 0.0, 0.3, 0.2;
        const Trace a = trace(spec);
        const double angle = 30.0, c = std::cos(angle * std::numbers::pi / 180), s = std::sin(angle * std::numbers::pi / 180);
        spec.support.bar_normal_deg = angle;
        spec.initial << 0.0, 0.0, c * 0.3 - s * 0.2, s * 0.3 + c * 0.2;
        const Trace b = trace(spec);
        int contact = 0;
        for (std::size_t i = 0; i < a.t.size(); ++i) {
            CHECK(a.zone[i] == b.zone[i]);
            CHECK(b.Fn[i] == doctest::Approx(a.Fn[i]).epsilon(1e-6).scale(1.0));
            CHECK(b.Ft[i] == doctest::Approx(a.Ft[i]).epsilon(1e-6).scale(1.0));
            contact += a.zone[i] != 0;
        }
        CHECK(contact > 100);
    }
}

TEST_CASE("skipping the wall Newton without a film changes the forces by under 1e-6 N") {
    RunSpec with = test::case1();
    with.support.wet = false;
    with.keep_history = true;
    with.history_every = 1;
    RunSpec without = with;
    without.skips.dry_wall_balance = false;
    const RunResult a = run_single(with), b = run_single(without);
    CHECK(a.history->max_change(*b.history, "Fn") < 1e-6);
    CHECK(a.metrics.contact_count == b.metrics.contact_count);
    CHECK(a.metrics.contact_count > 0);
}

TEST_CASE("every support type: the config selects it, and its wall gap is a distance along a unit normal") {
    for (const SupportType& t : support_types()) {
        CAPTURE(t.name);
        nlohmann::json cfg = {{"support", {{"type", t.name}}}};
        if (t.has_bar_normal) cfg["support"]["bar_normal_deg"] = 30.0;
        const RunSpec spec = parse_run_config(cfg).spec;
        CHECK(spec.support.geometry == t.geometry);
        CHECK(spec.support.wet == t.wet);
        const Eigen::Vector2d normal = bar_normal(spec.support);
        for (const Eigen::Vector2d& x : {Eigen::Vector2d(1e-4, 0), Eigen::Vector2d(-3e-5, 7e-5), Eigen::Vector2d(2e-5, -9e-5)}) {
            const WallGap g = wall_gap(t.geometry, normal, x);
            CHECK(g.n.norm() == test::approx(1.0));
            CHECK(g.e >= 0);
            CHECK(g.e == test::approx(x.dot(g.n)));  // the normal points toward the tube
            // A shape symmetric about its centre: the opposite position faces the other wall.
            if (!centrally_symmetric(t.geometry)) continue;
            const WallGap o = wall_gap(t.geometry, normal, -x);
            CHECK(o.e == test::approx(g.e));
            CHECK((o.n + g.n).norm() < 1e-12);
        }
    }
    CHECK(find_support_type("square") == nullptr);
}

TEST_CASE("a broached hole: the tube touches the land it moves toward, three lands without central symmetry, four with") {
    const Eigen::Vector2d n0(1.0, 0.0);
    // Toward the first land (0 deg): its own distance; toward 60 deg, between the trefoil's lands
    // at 0 and 120 deg, the nearer of the two at cos 60 of the distance.
    const WallGap a = wall_gap(SupportGeometry::trefoil, n0, {1e-4, 0.0});
    CHECK(a.e == test::approx(1e-4));
    CHECK((a.n - n0).norm() < 1e-15);
    const WallGap b = wall_gap(SupportGeometry::trefoil, n0, 1e-4 * Eigen::Vector2d(std::cos(std::numbers::pi / 3), std::sin(std::numbers::pi / 3)));
    CHECK(b.e == test::approx(0.5e-4));
    // Toward 180 deg the trefoil has no land: the two at +-120 deg take it at cos 60.
    CHECK(wall_gap(SupportGeometry::trefoil, n0, {-1e-4, 0.0}).e == test::approx(0.5e-4));
    CHECK(wall_gap(SupportGeometry::quatrefoil, n0, {-1e-4, 0.0}).e == test::approx(1e-4));
    CHECK(!centrally_symmetric(SupportGeometry::trefoil));
    CHECK(centrally_symmetric(SupportGeometry::quatrefoil));
}

TEST_CASE("a tube leaving the wall fast: no friction on a tensile force, and suction capped in contact too") {
    // In contact (the tube 1 um into the asperities) and leaving at 20 m/s: Hunt-Crossley's
    // K Xw (1 + 1.5 beta vn) is tensile, 1 + 1.5 * 0.3 * (-20) = -8 times K Xw.
    SupportParams p;
    p.friction.mu0 = 0.4;
    const FluidParams fluid;
    const Support dry(p, FluidParams{0.0, 0.0}, FilmParams{}, InertiaScheme::exact_added_mass);
    TubeResponse r;
    r.mobility = Eigen::Matrix2d::Identity() / 0.24;
    const double e = p.clearance_m - p.hs() - p.hr() + 1e-6;
    const SupportEval ev = dry.evaluate({0.0, e}, {0.5, -20.0}, r, SupportMemory{}, 1e-6);
    REQUIRE(ev.zone != Zone::fluid);
    CHECK(ev.Fn > 0);                               // tensile
    CHECK(ev.Fn <= p.max_suction_N() * (1 + 1e-12));  // capped at the cavitation limit, eq. (15)
    CHECK(ev.Ft == 0.0);                            // sliding at 0.5 m/s, but no compressive load
    // The same contact pressed (entering): friction p mu |Fn| (p the roughness blend of
    // eq. 12) opposes the slip.
    const SupportEval in = dry.evaluate({0.0, e}, {0.5, 0.1}, r, SupportMemory{}, 1e-6);
    REQUIRE(in.Fn < 0);
    CHECK(in.blend > 0);
    CHECK(in.Ft == test::approx(in.blend * in.mu_k * std::abs(in.Fn)));
    CHECK(in.Ft * in.vt < 0);
    // With a film, the cap holds in every zone: on the near half's suction, which is all but
    // 1e-5 of the film there.
    const Support wet(p, fluid, FilmParams{}, InertiaScheme::exact_added_mass);
    for (double vn : {-20.0, -5.0, -1.0}) {
        const SupportEval w = wet.evaluate({0.0, e}, {0.0, vn}, r, SupportMemory{}, 1e-6);
        CHECK(w.Fn_wall <= p.max_suction_N() * (1 + 1e-12));
        CHECK(w.Fn <= p.max_suction_N() * (1 + 1e-4));
    }
}

TEST_CASE("a centre crossing with a deflected wall: the film's force and the wall's balance carry over the flip") {
    // Issue 12's film-inertia point passes the centre with the wall deflected and ringing: its
    // film pushes the tube on one side of the centre and, with the memory flipped, pulls it on
    // the other. A cap on the whole pull (the paper's, exact against the wall) cut the force
    // from 20.7 to 12.2 N there, and the schemes parted at that crossing by 1 % of the later
    // impacts' peaks. On the film's two halves the force is the same on both sides.
    SupportParams p;
    p.K_N_per_m = 2.75e8;
    const Support sup(p, FluidParams{681.0, 2.3e-4}, FilmParams{}, InertiaScheme::exact_added_mass);
    TubeResponse r;
    r.mobility = Eigen::Matrix2d::Identity() / 0.24;
    // The wall deflected by 2e-8 m (K X0 = 5.5 N), ringing back: the film pushes the tube on.
    SupportMemory m;
    m.n = Eigen::Vector2d(1.0, 0.0);
    m.Xw_film = 2e-8;
    const double d = 1e-12, h = 1e-9;
    const SupportEval before = sup.evaluate({d, 0.0}, {-0.35, 0.0}, r, m, h);
    const SupportEval after = sup.evaluate({-d, 0.0}, {-0.35, 0.0}, r, m, h);
    REQUIRE(before.status == StepStatus::ok);
    REQUIRE(after.status == StepStatus::ok);
    CHECK(before.carry == 1.0);
    CHECK(after.carry == -1.0);
    CHECK(before.Fn < 0);  // a push on one side of the centre, a pull on the other
    CHECK(after.Fn > 0);
    // The same force, and the same wall mirrored, to the share's change over 2d (1e-8).
    CHECK((after.F - before.F).norm() <= 1e-7 * before.F.norm());
    CHECK(after.Xw_film == test::approx(-before.Xw_film).epsilon(1e-7));
    // The wall holds its half, the tube feels both: twice the wall's load at the centre.
    const double wall = p.K_N_per_m * before.Xw_film + 1.5 * p.beta_s_per_m * p.K_N_per_m * std::abs(before.Xw_film) * before.Xw_film_dot;
    CHECK(wall == test::approx(-before.Fn_wall).epsilon(1e-6));
    CHECK(before.Fn == test::approx(2 * before.Fn_wall).epsilon(1e-7));
    CHECK(!before.capped);
    CHECK(!after.capped);
}

TEST_CASE("the initial wall: undeformed 1 us before the start, or the balance at zero wall rates") {
    RunSpec s = test::case1(1e-6);
    s.initial[2] = 0.3;  // approaching the wall at 0.3 m/s from eps = 0.89
    const Tube2Dof sys = make_tube_2dof(s);
    const auto moving = start_trajectory(sys, s.initial, 0.0, InitialWall::undeformed);
    const auto settled = start_trajectory(sys, s.initial, 0.0, InitialWall::quasi_static);
    // Undeformed a microsecond ago, the wall is moving at t = 0; quasi-static, it is at rest in
    // the film's balance, K Xw = -Fn(e - Xw, vn) on its near half: deflected, with no rate.
    CHECK(moving.ev.support.Xw_film_dot != 0.0);
    CHECK(settled.ev.support.Xw_film_dot == 0.0);
    const double K = s.support.K_N_per_m, Xw = settled.ev.support.Xw_film;
    CHECK(Xw > 0);
    CHECK(K * Xw == test::approx(-settled.ev.support.Fn_wall).epsilon(1e-6));
    // Case 1 through the config: the roughness-entry force moves by 0.44 % (docs/MODEL.md).
    const RunConfig a = parse_run_config(read_json_file(test::source_path("configs/case1.json")));
    nlohmann::json doc = read_json_file(test::source_path("configs/case1.json"));
    doc["initial"]["wall"] = "quasi_static";
    const RunConfig b = parse_run_config(doc);
    CHECK(b.spec.integration.initial_wall == InitialWall::quasi_static);
    RunSpec sa = a.spec, sb = b.spec;
    sa.keep_history = sb.keep_history = false;
    const double fa = run_single(sa).metrics.normal_force_at_roughness_entry_N;
    const double fb = run_single(sb).metrics.normal_force_at_roughness_entry_N;
    CHECK(fb / fa - 1 == test::approx(0.0044).epsilon(0.1));
}

TEST_CASE("a soft wall left behind: no balance once the film gap reaches 2 Cr, with that reason") {
    // From the random grid of issue 12: a soft support (K 1.1e5 N/m) pushed 3.4 mm in by 742 N
    // through a 0.27 mm clearance. Leaving, the tube outruns the wall, which Hunt-Crossley
    // damping lets recover at about 1/(1.5 beta) = 0.6 m/s: the film gap grows to the diametral
    // clearance, where eq. (9)'s shifted hole closes on the far side and no balance is left.
    const nlohmann::json doc = {
        {"support", {{"clearance_m", 0.274e-3}, {"K_N_per_m", 1.1e5}, {"beta_s_per_m", 1.1}}},
        {"fluid", {{"viscosity_Pa_s", 0.0058}}},
        {"excitation", {{{"direction", "z"}, {"amplitude_N", 742.0}, {"frequency_Hz", 66.3}}}},
        {"integration", {{"duration_s", 0.02}}},
        {"output", {{"history_every", 1}}}};
    for (const Scheme scheme : {Scheme::rk4_added_mass, Scheme::dopri5_events}) {
        CAPTURE(static_cast<int>(scheme));
        RunSpec s = parse_run_config(doc).spec;
        s.integration.scheme = scheme;
        s.integration.dt_s = scheme == Scheme::dopri5_events ? 8e-6 : 1e-6;
        const RunResult r = run_single(s);
        REQUIRE(r.integration.status == StepStatus::wall_left_behind);
        const History& h = *r.history;
        const std::size_t last = h.size() - 1;
        const double Cr = s.support.clearance_m, beta = s.support.beta_s_per_m;
        const double y = h.column(History::index("y"))[last], z = h.column(History::index("z"))[last];
        const double vy = h.column(History::index("vy"))[last], vz = h.column(History::index("vz"))[last];
        const double vn = (y * vy + z * vz) / std::hypot(y, z);
        CHECK(h.column(History::index("hx"))[last] == test::approx(2 * Cr).epsilon(1e-3));
        CHECK(h.column(History::index("Xw"))[last] > Cr);  // deflected far more than the clearance
        CHECK(-vn > 1.0 / (1.5 * beta));                    // leaving faster than the wall recovers
        // A wall that recovers fast enough follows the tube: the same run completes.
        s.support.beta_s_per_m = 0.1;
        s.keep_history = false;
        CHECK(run_single(s).ok());
    }
}

TEST_CASE("a wall held at the shifted hole's end: a run that meets its step limit there says why") {
    // Point 286 of tools/wall_balance_grid.py (K 3.3e5 N/m, beta 1.2 s/m, 776 N at 176 Hz,
    // 0.4 mm clearance): the deflected wall recovers at the leaving tube's pace under the
    // suction cap, the film gap held at 2 Cr (1 - 3.5e-6), and the adaptive steps shrink to the
    // event tolerance until the step limit (2.5 million steps). The reason is the physical
    // one. The limit cut here to twice the run's largest-step count, so that it comes soon.
    const nlohmann::json doc = {
        {"support", {{"clearance_m", 0.399143e-3}, {"K_N_per_m", 3.31566e5}, {"beta_s_per_m", 1.19577},
                     {"friction", {{"mu0", 0.1804}}}}},
        {"fluid", {{"viscosity_Pa_s", 0.024875}}},
        {"excitation", {{{"direction", "z"}, {"amplitude_N", 775.72}, {"frequency_Hz", 175.80}}}},
        {"integration", {{"duration_s", 0.02}}}};
    const RunSpec s = parse_run_config(doc).spec;
    const Tube2Dof sys = make_tube_2dof(s);
    AdaptiveOptions o = adaptive_options(s.integration);
    o.max_steps_factor = 2;
    AdaptiveIntegrator<Tube2Dof, ArkImex<Tube2Dof>, PiController> integrator(sys, o);
    double hx_last = 0;
    const IntegrateResult r = integrate(sys, integrator, s.initial, 0.0, s.integration.duration_s,
                                        [&](const auto& sm) { hx_last = sm.ev.support.hx; });
    CHECK(r.status == StepStatus::wall_left_behind);
    CHECK(r.steps > 4000);  // the step limit, not a failed balance, ended it
    CHECK(hx_last / (2 * s.support.clearance_m) == test::approx(1.0).epsilon(numerics::kShiftedHoleEndRel));
    // Away from the shifted hole's end the step limit stays the step limit.
    Tube2Dof::Evaluation ev;
    CHECK(step_limit_cause(sys, ev) == StepStatus::step_limit);
    ev.support.at_shifted_hole_end = true;
    CHECK(step_limit_cause(sys, ev) == StepStatus::wall_left_behind);
}

namespace {

// A paper case under one contact-exit rule, its history on every step.
RunResult with_exit(const std::string& config, const char* exit) {
    nlohmann::json doc = read_json_file(test::source_path(config));
    doc["support"]["contact_exit"] = exit;
    doc["output"]["history_every"] = 1;
    return run_single(parse_run_config(doc).spec);
}

// The times the zone turns from contact to fluid.
std::vector<double> contact_ends(const History& h) {
    const std::vector<double>&t = h.column(History::index("t")), &zone = h.column(History::index("zone"));
    std::vector<double> ends;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (zone[i - 1] != 0 && zone[i] == 0) ends.push_back(t[i]);
    return ends;
}

long tensile_contact_samples(const History& h) {
    const std::vector<double>&Fn = h.column(History::index("Fn")), &zone = h.column(History::index("zone"));
    long n = 0;
    for (std::size_t i = 0; i < Fn.size(); ++i) n += zone[i] != 0 && Fn[i] > 0;
    return n;
}

}  // namespace

TEST_CASE("the contact exit: the carried film balance, or the asperities unloading") {
    // Case 2's light contact: the film balance carried through it holds the tube for 0.23 ms
    // after the Hunt-Crossley force has turned tensile (capped at the suction limit); under
    // `unloaded` the contact ends where the asperities stop pressing and the film takes over.
    const RunResult fb = with_exit("configs/case2.json", "film_balance");
    const RunResult un = with_exit("configs/case2.json", "unloaded");
    REQUIRE(fb.ok());
    REQUIRE(un.ok());
    CHECK(tensile_contact_samples(*fb.history) > 0);
    CHECK(tensile_contact_samples(*un.history) == 0);
    // The same contacts (no chatter at the new exit), the light one ending 0.23 ms earlier.
    const std::vector<double> a = contact_ends(*fb.history), b = contact_ends(*un.history);
    REQUIRE(a.size() == 3);
    REQUIRE(b.size() == a.size());
    CHECK(a[0] - b[0] == test::approx(0.23e-3).epsilon(0.05));
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(b[i] <= a[i]);
    // Case 1's fast impacts leave before it matters: its metrics agree to 1e-6 (docs/CONTACT.md).
    const RunResult c1 = with_exit("configs/case1.json", "film_balance");
    const RunResult c1u = with_exit("configs/case1.json", "unloaded");
    CHECK(c1u.metrics.max_normal_force_N == test::approx(c1.metrics.max_normal_force_N).epsilon(1e-6));
    CHECK(c1u.metrics.wear_work_rate_W == test::approx(c1.metrics.wear_work_rate_W).epsilon(1e-5));
    CHECK(tensile_contact_samples(*c1.history) > 0);
    CHECK(tensile_contact_samples(*c1u.history) == 0);
}
