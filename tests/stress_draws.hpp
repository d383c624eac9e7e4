// The randomised stress test's parameter sets (docs/STABILITY.md), shared by the stress test and
// the scheme comparison: set i is the i-th draw from a fixed seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>

#include "hxtube/analyses/single_run.hpp"
#include "hxtube/physics/squeeze_film.hpp"
#include "spec_helpers.hpp"

namespace hxtube::test {

inline constexpr std::uint64_t kStressSeed = 20261213;

struct Draw {
    RunSpec spec;
    double energy_in = 0;  // initial energy plus the most work the force can do
};

inline Draw draw(std::mt19937_64& rng) {
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto logu = [&](double a, double b) { return std::exp(uni(std::log(a), std::log(b))); };
    Draw d;
    RunSpec& s = d.spec;
    s.support.clearance_m = logu(0.05e-3, 1e-3);
    s.support.K_N_per_m = logu(1e5, 1e9);
    s.fluid.viscosity_Pa_s = logu(1e-4, 1.0);
    s.fluid.density_kg_per_m3 = uni(0, 2000);
    s.support.beta_s_per_m = uni(0, 2);
    s.support.friction.mu0 = uni(0, 1);
    s.support.length_over_diameter = uni(0.1, 2.0);
    const double F = uni(0, 1000), f = uni(5, 500);
    s.loads = test::harmonics({Harmonic{0, F * uni(0, 1), f, uni(0, 6.3)}, Harmonic{1, F * uni(0, 1), f * uni(0.3, 3), uni(0, 6.3)}});
    // Any state inside the clearance: radius up to 0.999 Cr, speed up to 1 m/s.
    const double r = s.support.clearance_m * std::sqrt(uni(0, 1)) * 0.999, a = uni(0, 6.3);
    const double v = uni(0, 1), b = uni(0, 6.3);
    s.initial << r * std::cos(a), r * std::sin(a), v * std::cos(b), v * std::sin(b);
    // The step the config validation asks for (w dt <= 0.5), and a few periods of the tube.
    const double w = std::sqrt((test::tube_2dof(s).stiffness_N_per_m + s.support.K_N_per_m) / test::tube_2dof(s).mass_kg);
    s.integration.dt_s = std::min(1e-6, 0.5 / w);
    s.integration.duration_s = 1000 * s.integration.dt_s;
    s.keep_history = false;
    const double m = test::tube_2dof(s).mass_kg, k = test::tube_2dof(s).stiffness_N_per_m;
    // Work of the force: at most |F| times the path, which the speed bound of this energy limits;
    // bounded crudely by |F| * (v0 + |F| T / m) * T.
    const double T = s.integration.duration_s, Fmax = std::abs(test::harmonic_to_edit(s.loads, 0).amplitude_N) +
                                                      std::abs(test::harmonic_to_edit(s.loads, 1).amplitude_N);
    // The fluid moving with the tube carries kinetic energy too: its added mass near the wall
    // can exceed the tube's.
    const FilmGeometry g{s.support.R(), s.support.clearance_m, s.support.L()};
    const FilmForce f0 = short_film(g, s.fluid, r, 0.0, 0.0);
    const double vn = v * std::cos(b - a), vt = v * std::sin(b - a);
    // A start inside the contact zone has its solid spring compressed already.
    const double Xc0 = std::max(0.0, r - s.support.clearance_m + s.support.hr() + s.support.hs());
    d.energy_in = 0.5 * m * v * v + 0.5 * (f0.Mn * vn * vn + f0.Mt * vt * vt) + 0.5 * k * r * r +
                  0.5 * s.support.K_N_per_m * Xc0 * Xc0 + Fmax * (v + Fmax * T / m) * T;
    return d;
}

// Set `i` of the sequence.
inline Draw draw_set(long i) {
    std::mt19937_64 rng(kStressSeed);
    Draw d;
    for (long k = 0; k <= i; ++k) d = draw(rng);
    return d;
}

// HXTUBE_STRESS_N sets, or `fallback`.
inline long stress_sets(long fallback) {
    const char* env = std::getenv("HXTUBE_STRESS_N");
    return env ? std::atol(env) : fallback;
}

}  // namespace hxtube::test
