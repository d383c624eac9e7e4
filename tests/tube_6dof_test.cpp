// The 6-DOF tube of eq. (21): frozen extra DOF reproduce the 2-DOF tube, the simply supported
// masses and stiffnesses give the beam's frequencies, friction at the contact point dissipates
// and twists and rocks the tube as it should.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "hxtube/physics/beam_fe.hpp"
#include "hxtube/time/rk4.hpp"
#include "hxtube/tubes/tube_6dof_model.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;
using std::numbers::pi;

namespace {

// The 2-DOF tube's y and z, everything else held.
Tube6DofParams frozen_like(const Tube2DofParams& t) {
    Tube6DofParams p = simply_supported_midspan(TubeSection{}, 0.6, 0.0);
    for (std::size_t i : {1u, 2u}) {
        p.mass[i] = t.mass_kg;
        p.stiffness[i] = t.stiffness_N_per_m;
        p.damping[i] = t.damping_N_s_per_m;
    }
    for (std::size_t i : {0u, 3u, 4u, 5u}) p.held[i] = true;
    return p;
}

double omega(const Tube6DofParams& p, std::size_t i) { return std::sqrt(p.stiffness[i] / p.mass[i]); }

}  // namespace

TEST_CASE("6-DOF tube with x, rx, ry, rz held reproduces the 2-DOF tube bit for bit, either scheme") {
    const std::pair<const char*, Scheme> runs[] = {{"configs/case1.json", Scheme::rk4_added_mass},
                                                   {"configs/case2.json", Scheme::rk4_added_mass},
                                                   {"configs/case1.json", Scheme::dopri5_events},
                                                   {"configs/case2.json", Scheme::dopri5_events}};
    for (const auto& [config, scheme] : runs) {
        CAPTURE(config);
        CAPTURE(static_cast<int>(scheme));
        RunSpec two = parse_run_config(read_json_file(test::source_path(config))).spec;
        two.history_every = 1;
        if (scheme == Scheme::dopri5_events) {
            two.integration.scheme = scheme;
            two.integration.dt_s = 8e-6;
        }
        RunSpec six = two;
        Tube6DofModel frozen;
        frozen.params = frozen_like(test::tube_2dof(two));
        six.tube = frozen;
        const RunResult a = run_single(two), b = run_single(six);
        REQUIRE(a.ok());
        REQUIRE(b.ok());
        REQUIRE(a.history->size() == b.history->size());
        for (std::size_t c = 0; c < History::columns.size(); ++c) {
            CAPTURE(History::columns[c].name);
            CHECK(a.history->column(c) == b.history->column(c));
        }
        CHECK(a.metrics.wear_work_rate_W == b.metrics.wear_work_rate_W);
        CHECK(a.metrics.contact_count > 0);
    }
}

TEST_CASE("6-DOF tube: each DOF has the frequency of the simply supported span's mode that moves it") {
    const TubeSection s;
    const double l = 0.6;
    const Tube6DofParams p = simply_supported_midspan(s, l, 0.0);
    const double EI = s.E_Pa * s.I(), m = s.mass_per_length();
    const double w1 = std::pow(pi / l, 2) * std::sqrt(EI / m), w2 = std::pow(2 * pi / l, 2) * std::sqrt(EI / m);
    CHECK(omega(p, 1) == test::approx(w1).epsilon(1e-12));
    CHECK(omega(p, 2) == test::approx(w1).epsilon(1e-12));
    CHECK(omega(p, 4) == test::approx(w2).epsilon(1e-12));
    CHECK(omega(p, 5) == test::approx(w2).epsilon(1e-12));
    CHECK(omega(p, 0) == test::approx(pi / l * std::sqrt(s.E_Pa / s.density_kg_per_m3)).epsilon(1e-12));
    CHECK(omega(p, 3) == test::approx(pi / l * std::sqrt(s.G() / s.density_kg_per_m3)).epsilon(1e-12));

    // The same span as Euler-Bernoulli finite elements, ends pinned and held axially and in
    // torsion: its first bending, axial and torsional modes and second bending mode.
    BeamModel b;
    b.length_m = l;
    b.elements = 40;
    b.shear_deformation = b.rotary_inertia = false;
    for (int n : {0, b.elements})
        for (int d : {0, 1, 2, 3}) b.constraints.push_back({n, d});
    const Modes modes = natural_modes(b, assemble(b), 0);
    auto lowest = [&](char plane, int k) {
        int seen = 0;
        for (Eigen::Index i = 0; i < modes.omega_rad_per_s.size(); ++i)
            if (modes.plane[static_cast<std::size_t>(i)] == plane && ++seen == k) return modes.omega_rad_per_s[i];
        return 0.0;
    };
    CHECK(omega(p, 1) == test::approx(lowest('y', 1)).epsilon(1e-3));
    CHECK(omega(p, 5) == test::approx(lowest('y', 2)).epsilon(1e-3));
    CHECK(omega(p, 0) == test::approx(lowest('x', 1)).epsilon(1e-3));
    CHECK(omega(p, 3) == test::approx(lowest('t', 1)).epsilon(1e-3));
    // The lateral modal mass is half the span's; the paper's 2-DOF tube (0.24 kg, 85 Hz) is close.
    CHECK(p.mass[1] == test::approx(m * l / 2));
    CHECK(omega(p, 1) / (2 * pi) == test::approx(85.0).epsilon(0.03));
}

TEST_CASE("6-DOF friction acts at the contact point: it dissipates mu |Fn| |v_slip| and twists the tube") {
    // A dry support: no film, so all the tangential force is friction.
    SupportParams sp;
    sp.wet = false;
    const Support support(sp, FluidParams{}, FilmParams{}, InertiaScheme::exact_added_mass);
    const Tube6DofParams p = simply_supported_midspan(TubeSection{}, 0.6, 0.0);
    const double r = sp.tube_radius();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int sliding = 0;
    for (int k = 0; k < 200; ++k) {
        const double angle = pi * u(rng);
        const Eigen::Vector2d n(std::cos(angle), std::sin(angle));
        const Eigen::Vector2d x = (sp.clearance_m + 2e-6 * (1 + u(rng))) * n;  // in full contact
        const Eigen::Vector2d v = 0.05 * Eigen::Vector2d(u(rng), u(rng));
        NodeExtraDofs extra;
        extra.v << 0.05 * u(rng), 10 * u(rng), 2 * u(rng), 2 * u(rng);
        for (int i = 0; i < 4; ++i) extra.mobility(i, i) = 1.0 / p.mass[static_cast<std::size_t>(std::array{0, 3, 4, 5}[static_cast<std::size_t>(i)])];
        TubeResponse resp;
        resp.mobility = Eigen::Matrix2d::Identity() / p.mass[1];
        resp.extra = &extra;
        SupportMemory mem;
        mem.in_contact = true;
        mem.mu_k = 0.4;
        const SupportEval ev = support.evaluate(x, v, resp, mem, 1e-6);
        REQUIRE(ev.zone == Zone::full_contact);
        const Eigen::Vector2d t(-n.y(), n.x());
        // Power of the support's tangential forces on all six DOF: the normal force's part is
        // the contact's own (elastic, Hunt-Crossley), the rest is friction at the slip velocity.
        const double power = (ev.F - ev.Fn * n).dot(v) + ev.F_extra.dot(extra.v);
        const Eigen::Vector2d slip(v.dot(t) + r * extra.v[1],
                                   extra.v[0] + r * (extra.v[2] * n.y() - extra.v[3] * n.x()));
        CHECK(ev.v_slip == test::approx(slip.norm()).epsilon(1e-12));
        if (ev.stick) continue;
        ++sliding;
        CHECK(power == test::approx(-0.4 * std::abs(ev.Fn) * ev.v_slip).epsilon(1e-10));
        // Its moments: r Ft about X; the axial force's r (nz, -ny) Fa about (Y, Z).
        CHECK(ev.F_extra[0] == ev.Fa);
        CHECK(ev.F_extra[1] == test::approx(r * ev.Ft).epsilon(1e-12));
        CHECK(ev.F_extra[2] == test::approx(r * n.y() * ev.Fa).epsilon(1e-12));
        CHECK(ev.F_extra[3] == test::approx(-r * n.x() * ev.Fa).epsilon(1e-12));
    }
    CHECK(sliding > 150);
}

TEST_CASE("6-DOF spin-down: a spinning or axially sliding tube pressed on a dry support sticks when predicted") {
    // The tube pressed on the support at y by a constant force, in static contact (vn = 0), its
    // surface sliding by spin about X or by an axial velocity. Friction mu0 |Fn| decelerates the
    // slip at mu0 |Fn| (1/m + r^2/I): the centre along t and the spin (circumferential), or the
    // axial mass and the rocking about Z (axial, n = +Y). Then the contact point sticks and
    // stays stuck.
    for (const bool spin : {true, false}) {
        CAPTURE(spin);
        RunSpec s;
        s.support.wet = false;
        s.support.beta_s_per_m = 0.0;
        s.integration.dt_s = 2e-7;
        s.integration.duration_s = 1.5e-3;
        s.keep_history = true;
        s.history_every = 1;
        s.tube = Tube6DofModel{};
        Tube6DofParams& p = s.tube.edit<Tube6DofModel>().params;
        p = simply_supported_midspan(TubeSection{}, 0.6, 0.0);
        // No springs but y's: once stuck, nothing pulls the contact point loose again.
        for (std::size_t i : {0u, 2u, 3u, 4u, 5u}) p.stiffness[i] = 0.0;
        const double F0 = 200.0, K = s.support.K_N_per_m, k = p.stiffness[1];
        const SupportParams& sp = s.support;
        const double e = (F0 + K * (sp.clearance_m - sp.hr() - sp.hs())) / (k + K);
        const double Fn = F0 - k * e;
        Harmonic push;
        push.direction = 0;
        push.amplitude_N = F0;
        push.waveform = Harmonic::Waveform::cosine;  // at 0 Hz: constant
        s.loads = test::harmonics({push});
        const double r = sp.tube_radius(), s0 = 0.1;
        Tube6Dof::State x0 = Tube6Dof::State::Zero();
        x0[1] = e;
        x0[spin ? 9 : 6] = spin ? s0 / r : s0;
        const double decel = sp.friction.mu0 * Fn * (spin ? 1 / p.mass[2] + r * r / p.mass[3] : 1 / p.mass[0] + r * r / p.mass[5]);
        const double t_stick = (s0 - sp.friction.stick_velocity_m_per_s) / decel;

        const Tube6Dof sys = make_tube_6dof(s);
        double t_measured = -1, max_slip_after = 0;
        integrate_const(sys, Rk4<Tube6Dof>{}, x0, 0.0, s.integration.duration_s, s.integration.dt_s, [&](const auto& sm) {
            const SupportEval& ev = sm.ev.support;
            REQUIRE(ev.zone == Zone::full_contact);
            if (t_measured < 0 && ev.stick) t_measured = sm.t;
            if (t_measured > 0 && sm.t < t_measured + 1e-3) max_slip_after = std::max(max_slip_after, ev.v_slip);
        });
        CHECK(t_measured == test::approx(t_stick).epsilon(0.02));
        CHECK(max_slip_after < sp.friction.stick_velocity_m_per_s);
    }
}
