// ark4_imex_events: the walls integrated with the tube (issue 12 item 8). Its order on a wet
// support, where the other schemes' wall rates come from differences over the memory; and the
// stress sets where that memory made the schemes disagree with their estimates.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>
#include <iomanip>
#include <vector>

#include "hxtube/time/integrator.hpp"
#include "run_config.hpp"
#include "stress_draws.hpp"
#include "test_support.hpp"

using namespace hxtube;

namespace {

// A free orbit inside the film's reach, never touching: Case 1's support with a soft wall (the
// film deflects it by a tenth of the clearance) and a film 30 times as viscous, so that the
// wall's own dynamics, relaxation and added mass, are in every step.
RunSpec wet_orbit() {
    RunSpec s = test::case1();
    s.support.K_N_per_m = 2e5;
    s.fluid.viscosity_Pa_s = 0.03;
    s.initial << 0.12e-3, 0.0, 0.0, 0.12;
    s.integration.duration_s = 2e-3;
    return s;
}

struct End { double y, Xw; };

template <class Stepper>
End end_state(const RunSpec& s, double dt) {
    const Tube2Dof sys = make_tube_2dof(s);
    FixedStepIntegrator<Tube2Dof, Stepper> integrator(dt);
    End e{NAN, NAN};
    int contacts = 0;
    const IntegrateResult r = integrate(sys, integrator, s.initial, 0.0, s.integration.duration_s, [&](const auto& sm) {
        e = {sm.x[0], sm.ev.support.Xw_film};
        contacts += sm.ev.support.zone != Zone::fluid;
    });
    REQUIRE(r.status == StepStatus::ok);
    REQUIRE(contacts == 0);
    return e;
}

// The run's peak normal force with the scheme, step (the largest, for an adaptive one) and rtol.
double peak_Fn(const RunSpec& s, Scheme scheme, double dt, double rtol) {
    RunSpec a = s;
    a.integration.scheme = scheme;
    a.integration.dt_s = dt;
    a.integration.rtol = rtol;
    const RunResult r = run_single(a);
    REQUIRE(r.ok());
    return r.metrics.max_normal_force_N;
}

}  // namespace

TEST_CASE("ark4_imex_events: the tube and its film-deflected wall converge together, at fourth order without the film's inertia") {
    RunSpec s = wet_orbit();
    const double Cr = s.support.clearance_m, dt = 1e-4;
    // The errors at dt, dt/2 and dt/4 against dt/32, in the tube's y and the wall's deflection.
    auto errors = [&](const RunSpec& spec) {
        const End ref = end_state<ArkImex<Tube2Dof>>(spec, dt / 32);
        CHECK(std::abs(ref.Xw) > 0.05 * Cr);  // the wall is deflected: its dynamics converge too
        std::vector<End> e;
        for (const double k : {1.0, 2.0, 4.0}) {
            const End a = end_state<ArkImex<Tube2Dof>>(spec, dt / k);
            e.push_back({std::abs(a.y - ref.y) / Cr, std::abs(a.Xw - ref.Xw) / Cr});
        }
        MESSAGE("density " << spec.fluid.density_kg_per_m3 << ": errors / Cr at dt, dt/2, dt/4: tube " << e[0].y << ", "
                           << e[1].y << ", " << e[2].y << "; wall " << e[0].Xw << ", " << e[1].Xw << ", " << e[2].Xw);
        return e;
    };
    // Without the film's inertia the wall is a first-order stiff ODE: both at the pair's order
    // (measured 4.7 and 4.0).
    RunSpec dry_inertia = s;
    dry_inertia.fluid.density_kg_per_m3 = 0;
    const std::vector<End> a = errors(dry_inertia);
    CHECK(std::log2(a[0].y / a[1].y) > 3.5);
    CHECK(std::log2(a[0].Xw / a[1].Xw) > 3.5);
    // With it the wall is a stiff second-order ODE (its added mass against K and the film's
    // damping), where the ESDIRK's stage order 2 shows (order reduction): the tube still at
    // about 3.5, the wall at 1.43 over the two halvings (measured; not yet at its asymptotic
    // rate), from an error of 3.6e-9 Cr; above the first order of RK4's memory (below).
    const std::vector<End> b = errors(s);
    CHECK(std::log2(b[0].y / b[1].y) > 3.0);
    CHECK(std::log2(b[0].Xw / b[2].Xw) / 2 > 1.25);
    CHECK(b[0].Xw < 1e-8);
    // RK4 on the same orbit, its wall by backward differences from the memory: first order,
    // and 1000 times the error at a quarter of the step.
    const End ref = end_state<ArkImex<Tube2Dof>>(s, dt / 32);
    const End r1 = end_state<Rk4<Tube2Dof>>(s, dt / 4), r2 = end_state<Rk4<Tube2Dof>>(s, dt / 8);
    const double rk4 = std::abs(r1.y - ref.y) / Cr;
    MESSAGE("RK4 at dt/4, dt/8: " << rk4 << ", " << std::abs(r2.y - ref.y) / Cr << " Cr");
    CHECK(std::log2(rk4 * Cr / std::abs(r2.y - ref.y)) < 1.5);
    CHECK(rk4 > 1000 * b[0].y);
}

TEST_CASE("ark4_imex_events: a diametral orbit through the centre of a wet hole converges to dopri5_events' limit") {
    // The tube crosses the centre along y with the wall deflected, so that every crossing flips
    // the wall's memory within one step (docs/SCHEMES.md): the stages' rates must follow it.
    RunSpec s = wet_orbit();
    s.initial << 0.12e-3, 0.0, -0.3, 0.0;
    s.integration.duration_s = 4e-3;
    auto peak = [&](Scheme scheme, double rtol) { return peak_Fn(s, scheme, s.integration.dt_s, rtol); };
    const double dp = peak(Scheme::dopri5_events, 1e-10), ark = peak(Scheme::ark4_imex_events, 1e-10);
    const double ark_default = peak(Scheme::ark4_imex_events, 1e-7);
    MESSAGE(std::setprecision(10) << "peak Fn: dopri5_events at 1e-10 " << dp << " N, ark4_imex_events at 1e-10 " << ark << " N, at 1e-7 "
                                               << ark_default << " N");
    CHECK(ark == test::approx(dp).epsilon(1e-6));
    // Measured 4e-5 off at 1e-7 when the step's first stage took the rates along the normal of
    // the memory before (a crossing's flip applied twice).
    CHECK(ark_default == test::approx(dp).epsilon(1e-5));
}

// RK4's fine steps: skipped under the sanitizers (test::sanitized); numbers, not memory.
TEST_CASE("ark4_imex_events: issue 12's film-inertia point, where every scheme converges to one peak" *
          doctest::skip(test::sanitized())) {
    // K 2.75e8 N/m, 2.3e-4 Pa s, 681 kg/m^3, a 918 N force, a start at 0.92 m/s (the rest
    // Case 1's): a stiff contact under a dense, nearly inviscid film, where the memory's
    // differenced wall acceleration had RK4 and dopri5_events 15x apart. Three impacts in
    // 2 ms, the tube crossing the centre between them with the wall deflected and ringing:
    // with the paper's cap on the whole film force the crossing cut the force (docs/CONTACT.md,
    // "the film's two halves") and the schemes parted there by 1 % of the later peaks.
    RunSpec s = test::case1();
    s.support.K_N_per_m = 2.75e8;
    s.fluid.viscosity_Pa_s = 2.3e-4;
    s.fluid.density_kg_per_m3 = 681;
    s.loads = test::harmonics({Harmonic{0, 918.0, 120.0, 0.0}});
    s.initial << 0.0, 0.0, 0.92, 0.0;
    s.integration.duration_s = 2e-3;
    auto peak = [&](Scheme scheme, double dt, double rtol) { return peak_Fn(s, scheme, dt, rtol); };
    const double ark_tight = peak(Scheme::ark4_imex_events, 1e-6, 1e-10), dp_tight = peak(Scheme::dopri5_events, 1e-6, 1e-10);
    const double ark7 = peak(Scheme::ark4_imex_events, 8e-6, 1e-7), ark8 = peak(Scheme::ark4_imex_events, 8e-6, 1e-8);
    const double rk16 = peak(Scheme::rk4_added_mass, 1e-6 / 16, 1e-7), rk64 = peak(Scheme::rk4_added_mass, 1e-6 / 64, 1e-7);
    MESSAGE(std::setprecision(10) << "peak Fn: ark4_imex_events " << ark_tight << " N (rtol 1e-10, 1 us), " << ark7 << " N (1e-7), "
                                  << ark8 << " N (1e-8); dopri5_events " << dp_tight << " N (1e-10); rk4 at 1/16 us " << rk16
                                  << " N, 1/64 us " << rk64 << " N");
    // The second impact's (measured): 8553.4386 and 8553.4409 N at rtol 1e-10; the IMEX
    // scheme 8553.3818 N at 1e-7 (the default; 1027 steps against dopri5_events' 11404 for
    // 8553.66 N) and 8553.4191 N at 1e-8; RK4 8546.84 and 8551.83 N, first order toward
    // them (the memory's wall). Before the carried cap's switches were events the IMEX scheme
    // gave 8557.52 N at 1e-7, 4.1 N off (the test below).
    CHECK(ark_tight == test::approx(dp_tight).epsilon(1e-6));
    CHECK(ark7 == test::approx(ark_tight).epsilon(1e-5));
    CHECK(ark8 == test::approx(ark_tight).epsilon(1e-5));
    const double e16 = std::abs(rk16 - ark_tight), e64 = std::abs(rk64 - ark_tight);
    CHECK(e64 < e16 / 3);
    CHECK(e64 < 2e-4 * ark_tight);
}

// Numbers, not memory: skipped under the sanitizers (test::sanitized).
TEST_CASE("ark4_imex_events: a carried wall that reaches its suction cap and leaves it within one step (stress set 1636)" *
          doctest::skip(test::sanitized())) {
    // Stress set 1636 with the Lagrangian inertia (K 6.6e8 N/m, 1.4e-4 Pa s, 1675 kg/m^3):
    // while the tube leaves its second contact, the film balance carried through the contact
    // reaches its suction cap at 0.23 m/s, stops there (under the cap the wall is a massless
    // spring) and leaves it 20 ns later. A 9 ns step whose ends both lie off the cap stepped
    // over the stop, left the wall at 6 mm/s instead of at rest, and the later impacts gained
    // energy: 18523 N at the default rtol against 9707.2 N converged. The IMEX step now
    // reports a wall's cap turning on or off in any stage as a switch, which the integrator
    // locates (docs/SCHEMES.md, "A switch inside a step").
    RunSpec s = test::draw_set(1636).spec;
    s.film.convective_inertia = ConvectiveInertia::lagrangian;
    auto peak = [&](double rtol) { return peak_Fn(s, Scheme::ark4_imex_events, s.integration.dt_s, rtol); };
    const double p6 = peak(1e-6), p7 = peak(1e-7), p8 = peak(1e-8), p10 = peak(1e-10);
    MESSAGE(std::setprecision(10) << "peak Fn at rtol 1e-6, 1e-7, 1e-8, 1e-10: " << p6 << ", " << p7 << ", " << p8 << ", " << p10 << " N");
    // Measured: 9705.40, 9706.52, 9706.87, 9707.15 N, rising to dopri5_events' 9707.29 N at 1e-10.
    CHECK(p7 == test::approx(p10).epsilon(2e-4));
    CHECK(p6 < p7);
    CHECK(p7 < p8);
    CHECK(p8 < p10);
}

TEST_CASE("ark4_imex_events: Cases 1 and 2's peak forces within their error estimate of the limit at every rtol") {
    // As shipped (8 us largest step; the default scheme), rtol 1e-6 .. 1e-9, against rtol 1e-10
    // at a 2 us largest step: the estimate is the one sweeps store (the run again at rtol/10
    // and half the largest step, which most of this scheme's steps are, so that it also sees
    // the error of a peak refined from samples 8 us apart).
    for (const char* name : {"configs/case1.json", "configs/case2.json"}) {
        CAPTURE(name);
        RunSpec base = parse_run_config(read_json_file(test::source_path(name))).spec;
        REQUIRE(base.integration.scheme == Scheme::ark4_imex_events);  // the default
        auto peaks = [&](const IntegrationParams& p) {
            RunSpec s = base;
            s.integration = p;
            const RunResult r = run_single(s);
            REQUIRE(r.ok());
            return std::vector<double>{r.metrics.max_normal_force_N, r.metrics.max_tangential_force_N};
        };
        IntegrationParams tight = base.integration;
        tight.rtol = 1e-10;
        tight.dt_s = 2e-6;
        const std::vector<double> ref = peaks(tight);
        for (double rtol = 1e-6; rtol > 0.5e-9; rtol /= 10) {
            IntegrationParams p = base.integration;
            p.rtol = rtol;
            const std::vector<double> m = peaks(p), mr = peaks(refined(p));
            for (std::size_t k = 0; k < m.size(); ++k) {
                CAPTURE(rtol);
                CAPTURE(k);
                const double err = std::abs(m[k] - ref[k]), est = estimated_error(p.scheme, m[k], mr[k]);
                MESSAGE(std::setprecision(12) << m[k] << " against " << ref[k] << ": error " << err << " N, estimate " << est << " N");
                // An error a tenth of the tolerance's needs no estimate; above, the estimate
                // (the difference of two runs, small by chance at times) within 2x.
                CHECK((err <= 2 * est || err <= 0.1 * rtol * std::abs(m[k])));
            }
        }
    }
}
