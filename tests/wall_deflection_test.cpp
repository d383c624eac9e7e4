// The safeguarded Newton iteration for the wall deflection.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "hxtube/physics/support.hpp"
#include "hxtube/physics/wall_deflection.hpp"

using namespace hxtube;

TEST_CASE("solver stays inside its bracket on a residual singular at both ends") {
    const double lo = -1.0, hi = 1.0;
    int outside = 0;
    // Like the wall balance: -inf at lo, +inf at hi, root near the closing end.
    auto R = [&](double x) {
        if (!(x > lo && x < hi)) ++outside;
        return 1e3 * x - 1.0 / (x - lo) + 1e-3 / (hi - x) + 5e3;
    };
    for (double guess : {-0.999999, -0.5, 0.0, 0.9, 0.999999}) {
        const WallSolve s = solve_wall_deflection(R, guess, lo, hi);
        CHECK(s.converged);
        CHECK(std::abs(R(s.Xw)) < 1e-6 * 5e3);
    }
    CHECK(outside == 0);
}

TEST_CASE("solver: an earlier solve's slope saves an evaluation and finds the same root; a wrong one still converges") {
    const double lo = -1.0, hi = 1.0;
    int evaluations = 0;
    auto R = [&](double x) {
        ++evaluations;
        return 1e3 * x - 1.0 / (x - lo) + 1e-3 / (hi - x) + 5e3;
    };
    const WallSolve first = solve_wall_deflection(R, -0.5, lo, hi);
    const int plain = evaluations;
    REQUIRE(first.converged);
    REQUIRE(first.slope > 0);
    // A neighbouring solve (the residual shifted, as the next stage's) from the first's slope.
    auto shifted = [&](double x) { return R(x) + 1.0; };
    evaluations = 0;
    const WallSolve fd = solve_wall_deflection(shifted, first.Xw, lo, hi);
    const int without = evaluations;
    evaluations = 0;
    const WallSolve hinted = solve_wall_deflection(shifted, first.Xw, lo, hi, {}, first.slope);
    CHECK(hinted.converged);
    CHECK(evaluations < without);
    CHECK(std::abs(shifted(hinted.Xw)) <= numerics::kWallResidualTol_N);
    CHECK(std::abs(hinted.Xw - fd.Xw) <= 2 * numerics::kWallResidualTol_N / first.slope);
    for (double wrong : {1e-3 * first.slope, 1e3 * first.slope}) {
        const WallSolve w = solve_wall_deflection(shifted, first.Xw, lo, hi, {}, wrong);
        CHECK(w.converged);
        CHECK(std::abs(shifted(w.Xw)) <= numerics::kWallResidualTol_N);
    }
    CHECK(plain > 2);
}

TEST_CASE("wall balance eq. (9) converges for eps_e up to 0.9999 at any approach speed") {
    SupportParams s;
    s.roughness_m = 1e-12;   // push the contact zone out of the way to reach eps_e -> 1
    s.inclination_deg = 0.0;
    FluidParams f;
    FilmParams film;
    const Support sup(s, f, film, InertiaScheme::exact_added_mass);
    TubeResponse r;
    r.mobility = Eigen::Matrix2d::Identity() / 0.24;
    const double Cr = s.clearance_m, K = s.K_N_per_m, beta = s.beta_s_per_m;
    int max_iterations = 0;
    for (double eps : {0.0, 0.3, 0.9, 0.99, 0.999, 0.9999})
        for (double vn : {-1.0, -0.01, 0.0, 0.01, 0.3, 1.0})
            for (double h : {0.0, 1e-8, 1e-6, 1e-4}) {
                SupportMemory mem;
                const double e = eps * Cr;
                const SupportEval ev = sup.evaluate({e, 0.0}, {vn, 0.2}, r, mem, h);
                CAPTURE(eps); CAPTURE(vn); CAPTURE(h);
                REQUIRE(ev.status == StepStatus::ok);
                max_iterations = std::max(max_iterations, ev.newton_iterations);
                // The physical range: the effective film stays open.
                CHECK(std::abs(e - ev.Xw) < Cr);
                if (ev.zone == Zone::fluid) {
                    const double wall = K * ev.Xw + 1.5 * beta * K * std::abs(ev.Xw) * ev.Xw_dot;
                    // The wall holds the near half's load. To 1e-5 N: at eps_e = 0.9999 and h = 1e-8 s
                    // the residual's slope is so steep that one ulp of Xw moves it by micronewtons.
                    CHECK(std::abs(wall + ev.Fn_wall) <= 1e-6 * std::abs(ev.Fn_wall) + 1e-5);
                    if (!ev.capped) CHECK(std::abs(ev.Fn_wall - near_half_share(eps) * ev.Fn) <= 1e-12 * std::abs(ev.Fn));
                }
            }
    MESSAGE("largest Newton iteration count: " << max_iterations);
    CHECK(max_iterations < 80);
}

TEST_CASE("the wall balance resolves the film's inertia at femtosecond steps: its rates carry no cancellation") {
    // The balance solves for the trial's departure q from the memory's predictor X0 + h X0',
    // with X'' = q / h^2. Differencing the deflection itself left X'' no finer than X0's last
    // bit over h^2 (measured so: 15377, 15385, 1.1e5, 6.2e8 m/s^2 at h = 1e-10 .. 1e-16 s), and
    // the film's inertia force as noisy; at rtol 1e-10 that stopped the adaptive schemes near
    // the suction cap and contact entry (docs/ACCURACY.md, "The tightest tolerance").
    SupportParams s;
    FluidParams f;
    FilmParams film;
    const Support sup(s, f, film, InertiaScheme::exact_added_mass);
    TubeResponse r;
    r.mobility = Eigen::Matrix2d::Identity() / 0.24;
    const double Cr = s.clearance_m;
    const Eigen::Vector2d v{0.5, 0.2};
    // A deflected, moving wall: the balance 1 us after the undeformed one, on a squeeze.
    const Eigen::Vector2d x = Eigen::Vector2d{0.9 * Cr, 0.0};
    const SupportEval before = sup.evaluate(x - 1e-6 * v, v, r, SupportMemory{}, 1e-6);
    REQUIRE(before.status == StepStatus::ok);
    const SupportMemory mem = Support::commit(before, Eigen::Vector2d::Zero());
    REQUIRE(std::abs(mem.Xw_film) > 1e-8);
    // The same motion a step h later: as h -> 0 the wall's acceleration tends to the one that
    // balances the film at the memory's state.
    std::vector<double> ddot;
    for (const double h : {1e-10, 1e-12, 1e-14, 1e-16}) {
        const SupportEval ev = sup.evaluate(x + h * v, v, r, mem, h);
        CAPTURE(h);
        REQUIRE(ev.status == StepStatus::ok);
        ddot.push_back(ev.Xw_film_ddot);
    }
    MESSAGE("X'' at h = 1e-10 .. 1e-16 s: " << ddot[0] << ", " << ddot[1] << ", " << ddot[2] << ", " << ddot[3] << " m/s^2");
    for (const std::size_t i : {0, 2, 3}) CHECK(std::abs(ddot[i] - ddot[1]) <= 1e-6 * std::abs(ddot[1]) + 1e-3);
}
