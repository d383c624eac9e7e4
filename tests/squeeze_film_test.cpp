// Squeeze-film forces: limits, the printed form, the finite-length model and F_mod.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "hxtube/physics/squeeze_film.hpp"
#include "test_support.hpp"

using namespace hxtube;
using std::numbers::pi;

namespace {

// eq. (1) exactly as printed (with the sheet's reading of the tangential line), in terms of
// eps, eps', eps'', Psi', Psi''. Only usable away from eps = 0 and 1.
struct Printed { double Fn, Ft; };
Printed printed_eq1(const FilmGeometry& g, const FluidParams& f, double e, double vn, double vt,
                    double an, double at) {
    const double Cr = g.Cr, A = g.L * g.L * g.L * g.R, mu = f.viscosity_Pa_s, rho = f.density_kg_per_m3;
    const double eps = e / Cr, gam = std::sqrt(1 - eps * eps);
    const double epsd = vn / Cr, psid = vt / e;
    const double epsdd = (an + vt * vt / e) / Cr;
    const double psidd = (at - 2 * vn * vt / e) / e;
    const double Fn = -mu * pi * (1 + 2 * eps * eps) / (Cr * Cr * std::pow(gam, 5)) * epsd -
                      rho * pi * (1 - gam) / (6 * eps * eps * gam) * epsdd -
                      rho * 3 * pi / (20 * std::pow(eps, 3)) * (2 - (2 - 3 * eps * eps) / std::pow(gam, 3)) * epsd * epsd +
                      rho * pi * (1 - gam) / (6 * eps * eps * gam) * (1 - 0.9 * (1 - gam)) * eps * psid * psid;
    const double Ft = -mu * pi / (Cr * Cr * std::pow(gam, 3)) * eps * psid -
                      rho * pi * (1 - gam) / (6 * eps * eps) * eps * psidd -
                      rho * pi * (1 - gam) / (3 * eps * eps) * (1 + 0.9 * (1 - gam) / gam) * epsd * psid;
    return {Fn * A, Ft * A};
}

}  // namespace

TEST_CASE("short film at e = 0 is eq. (18): isotropic viscous and added-mass terms") {
    const FilmGeometry g = test::paper_geometry();
    const FluidParams f;
    const double A = g.L * g.L * g.L * g.R;
    const FilmForce F = short_film(g, f, 0.0, 0.3, -0.2);
    const double c = f.viscosity_Pa_s * pi * A / std::pow(g.Cr, 3);
    CHECK(F.Fn0 == test::approx(-c * 0.3).epsilon(1e-14));
    CHECK(F.Ft0 == test::approx(c * 0.2).epsilon(1e-14));
    CHECK(F.Mn == test::approx(f.density_kg_per_m3 * pi * A / (12 * g.Cr)).epsilon(1e-14));
    CHECK(F.Mt == test::approx(F.Mn).epsilon(1e-14));
    // The sheet's numbers for the paper's support: 1.83 N s/m and about 5.5 g.
    CHECK(c == test::approx(1.83).epsilon(0.005));
    CHECK(F.Mn == test::approx(5.5e-3).epsilon(0.01));
}

TEST_CASE("short film is smooth through e = 0 (no switch to eq. 18 needed)") {
    const FilmGeometry g = test::paper_geometry();
    const FluidParams f;
    const FilmForce F0 = short_film(g, f, 0.0, 0.3, 0.2);
    for (double eps : {1e-12, 1e-9, 1e-6}) {
        const FilmForce F = short_film(g, f, eps * g.Cr, 0.3, 0.2);
        CHECK(std::abs(F.Fn0 - F0.Fn0) <= 1e-5 * std::abs(F0.Fn0) * (eps / 1e-6));
        CHECK(std::abs(F.Mn - F0.Mn) <= 1e-5 * F0.Mn * (eps / 1e-6));
    }
}

TEST_CASE("cancellation-free form equals the printed eq. (1) at moderate eccentricity") {
    const FilmGeometry g = test::paper_geometry();
    const FluidParams f;
    for (double eps : {0.2, 0.5, 0.8, 0.95}) {
        for (auto [vn, vt, an, at] : {std::array{0.1, 0.05, 30.0, -20.0}, std::array{-0.3, 0.2, -50.0, 10.0}}) {
            const double e = eps * g.Cr;
            const FilmForce F = short_film(g, f, e, vn, vt);
            const Printed P = printed_eq1(g, f, e, vn, vt, an, at);
            CHECK(F.normal(an) == test::approx(P.Fn).epsilon(1e-9));
            CHECK(F.tangential(at) == test::approx(P.Ft).epsilon(1e-9));
        }
    }
}

TEST_CASE("signed e continues the film force through the hole centre (mirror symmetry)") {
    const FilmGeometry g = test::paper_geometry();
    const FluidParams f;
    // The state (e, vn, vt) seen from -n is (-e, -vn, -vt); forces flip with the frame.
    const FilmForce a = short_film(g, f, 0.4 * g.Cr, 0.2, 0.1);
    const FilmForce b = short_film(g, f, -0.4 * g.Cr, -0.2, -0.1);
    CHECK(a.Fn0 == test::approx(-b.Fn0).epsilon(1e-14));
    CHECK(a.Ft0 == test::approx(-b.Ft0).epsilon(1e-14));
    CHECK(a.Mn == test::approx(b.Mn).epsilon(1e-14));
}

TEST_CASE("side-leakage factor: series and direct forms agree where they meet") {
    for (double x : {0.1, 0.3, 1.0}) {
        const long double xl = x;
        const double exact = static_cast<double>(1.0L - std::tanh(xl) / xl);
        CHECK(side_leakage(x) == test::approx(exact).epsilon(1e-13));
    }
    const double below = side_leakage(std::nextafter(0.1, 0.0)), at = side_leakage(0.1);
    CHECK(below == test::approx(at).epsilon(1e-13));
    CHECK(side_leakage(1e-4) == test::approx(1e-8 / 3).epsilon(1e-8));
}

TEST_CASE("the near half's share of the squeeze force: the half-film integral of cos^2 / (1 - eps cos)^3") {
    // Simpson's rule on the pressure's moment over each half (|theta| < pi/2 on the near side,
    // where the gap is Cr (1 - eps cos theta)), against the closed form.
    auto half = [](double eps, double side) {
        const int n = 20000;
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double th = -pi / 2 + pi * i / n, c = std::cos(th);
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            sum += w * c * c / std::pow(1.0 - side * eps * c, 3);
        }
        return sum * pi / (3.0 * n);
    };
    for (const double eps : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.95}) {
        CAPTURE(eps);
        const double near = half(eps, 1.0), far = half(eps, -1.0);
        CHECK(near_half_share(eps) == test::approx(near / (near + far)).epsilon(1e-9));
        CHECK(near_half_share(-eps) == test::approx(1.0 - near_half_share(eps)).epsilon(1e-12));
        // Both halves together: eq. (1)'s viscous factor pi (1 + 2 eps^2) / (1 - eps^2)^(5/2).
        CHECK(near + far == test::approx(pi * (1 + 2 * eps * eps) / std::pow(1 - eps * eps, 2.5)).epsilon(1e-9));
    }
    CHECK(near_half_share(0.0) == 0.5);
    CHECK(near_half_share(1.0) == 1.0);
    CHECK(near_half_share(1.5) == 1.0);  // beyond the clearance (in contact): the near wall's
    CHECK(near_half_share(0.9) > 0.9994);
}

TEST_CASE("finite-length film eq. (23) tends to eq. (1) as L/D -> 0, term by term") {
    const FluidParams f;
    for (double eps : {0.1, 0.5, 0.9}) {
        double prev_err[3] = {1, 1, 1};
        for (double LD : {0.1, 0.05, 0.025, 0.0125}) {
            const FilmGeometry g = test::paper_geometry(LD);
            const double e = eps * g.Cr;
            // Viscous term alone (no inertia), added mass, and convective term (vn^2) separately.
            const double visc = finite_film_1d(g, f, e, 0.1, false).Fn0 / short_film(g, f, e, 0.1, 0.0, false).Fn0;
            const FilmForce fi = finite_film_1d(g, f, e, 0.0), si = short_film(g, f, e, 0.0, 0.0);
            const double mass = fi.Mn / si.Mn;
            const FilmForce fc = finite_film_1d(g, f, e, 0.1), sc = short_film(g, f, e, 0.1, 0.0);
            const double conv = (fc.Fn0 - finite_film_1d(g, f, e, 0.1, false).Fn0) /
                                (sc.Fn0 - short_film(g, f, e, 0.1, 0.0, false).Fn0);
            const double err[3] = {std::abs(visc - 1), std::abs(mass - 1), std::abs(conv - 1)};
            for (int i = 0; i < 3; ++i) {
                // The ratio is 1 - O((L/D)^2): halving L/D cuts the error about fourfold.
                if (LD < 0.1) CHECK(err[i] < 0.3 * prev_err[i]);
                prev_err[i] = err[i];
            }
        }
        for (double v : prev_err) CHECK(v < 2e-3);
    }
}

TEST_CASE("finite-length film is weaker than the short model at L/D = 1") {
    // The paper's motivation for F_mod: the short model over-estimates (ratio about 1.45).
    const FilmGeometry g = test::paper_geometry(1.0);
    const FluidParams f;
    const double ratio = short_film(g, f, 0.5 * g.Cr, 0.1, 0.0, false).Fn0 /
                         finite_film_1d(g, f, 0.5 * g.Cr, 0.1, false).Fn0;
    CHECK(ratio > 1.2);
    CHECK(ratio < 2.5);
}

TEST_CASE("F_mod of eq. (24)") {
    CHECK(fmod_factor(0.0, {}) == 1.0);
    CHECK(fmod_factor(1.0, {}) == test::approx(1.0 / 1.4337).epsilon(1e-14));
    CHECK(fmod_factor(2.0, {0.1, 0.2}) == test::approx(1.0 / 2.0).epsilon(1e-14));
}

TEST_CASE("fluid inertia and energy: the Lagrangian terms conserve it, eq. (1)'s make it as the tube leaves") {
    // An inviscid film along a prescribed orbit: the power of the inertia forces on the tube,
    // P = F . v, against the rate of the fluid's kinetic energy T = (Mn v_n^2 + Mt v_t^2)/2.
    // Lagrange's equations for T give P = -dT/dt exactly. Eq. (1)'s convective terms are 1.8
    // times those, so that, with K0 = rho pi L^3 R / (6 Cr), P + dT/dt = -0.4 K0 e (1 + 2 gamma)
    // v_n^3 / (Cr^2 gamma^3 (1 + gamma)^2) - 1.2 K0 e v_n v_t^2 / (Cr^2 gamma (1 + gamma)^2):
    // energy made when the tube leaves the wall (v_n < 0), taken when it approaches.
    const FilmGeometry g = test::paper_geometry(1.0);
    const FluidParams f{1000.0, 0.0};
    const double Cr = g.Cr, w = 2 * pi * 50, K0 = f.density_kg_per_m3 * pi * g.L * g.L * g.L * g.R / (6 * Cr);
    struct Orbit { double e, vn, vt, an, at; };
    auto orbit = [&](double t) {
        const double e = Cr * (0.55 + 0.4 * std::sin(w * t)), ed = Cr * 0.4 * w * std::cos(w * t);
        const double edd = -Cr * 0.4 * w * w * std::sin(w * t);
        const double pd = 0.7 * w - 0.26 * w * std::sin(1.3 * w * t), pdd = -0.338 * w * w * std::cos(1.3 * w * t);
        return Orbit{e, ed, e * pd, edd - e * pd * pd, e * pdd + 2 * ed * pd};
    };
    auto kinetic = [&](double t) {
        const Orbit o = orbit(t);
        const FilmForce F = short_film(g, f, o.e, o.vn, o.vt);
        return 0.5 * (F.Mn * o.vn * o.vn + F.Mt * o.vt * o.vt);
    };
    for (double t = 0.0013; t < 0.02; t += 0.0017) {
        CAPTURE(t);
        const Orbit o = orbit(t);
        const double dt = 1e-7, dTdt = (kinetic(t + dt) - kinetic(t - dt)) / (2 * dt);
        const double scale = std::abs(dTdt) + 1e-3;
        for (const ConvectiveInertia c : {ConvectiveInertia::lagrangian, ConvectiveInertia::paper}) {
            const FilmForce F = short_film(g, f, o.e, o.vn, o.vt, true, c);
            const double P = F.normal(o.an) * o.vn + F.tangential(o.at) * o.vt;
            const double gam = std::sqrt(1 - o.e * o.e / (Cr * Cr)), opg = 1 + gam;
            const double made = c == ConvectiveInertia::lagrangian
                                    ? 0.0
                                    : -0.4 * K0 * o.e * (1 + 2 * gam) * std::pow(o.vn, 3) / (Cr * Cr * std::pow(gam, 3) * opg * opg) -
                                          1.2 * K0 * o.e * o.vn * o.vt * o.vt / (Cr * Cr * gam * opg * opg);
            CHECK(P + dTdt == doctest::Approx(made).epsilon(1e-6).scale(scale));
        }
    }
}
