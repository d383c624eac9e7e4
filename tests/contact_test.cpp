// Contact laws: Hunt-Crossley, the roughness blend, impact-angle friction, stick-slip.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <initializer_list>

#include "hxtube/physics/contact.hpp"

using namespace hxtube;

TEST_CASE("roughness blend p: 0 and 1 at the zone edges with zero slope, monotone between") {
    const double hs = 3.5e-6, hr = 3e-6;
    CHECK(std::abs(roughness_blend(hs + hr, hs, hr)) <= 1e-15);
    CHECK(roughness_blend(hs, hs, hr) == test::approx(1.0).epsilon(1e-15));
    CHECK(roughness_blend(hs + 0.5 * hr, hs, hr) == test::approx(0.5));
    const double d = 1e-6 * hr;
    CHECK(std::abs(roughness_blend(hs + hr - d, hs, hr) - roughness_blend(hs + hr, hs, hr)) / d < 1e-3 / hr);
    CHECK(std::abs(roughness_blend(hs + d, hs, hr) - roughness_blend(hs, hs, hr)) / d < 1e-3 / hr);
    double prev = 0;
    for (int i = 0; i <= 100; ++i) {
        const double p = roughness_blend(hs + hr * (1 - i / 100.0), hs, hr);
        CHECK(p >= prev);
        prev = p;
    }
    CHECK(roughness_blend(0.0, hs, hr) == 1.0);
    CHECK(roughness_blend(1e-3, hs, hr) == 0.0);
}

TEST_CASE("impact-angle friction, eq. (4)") {
    FrictionParams p;
    CHECK(impact_angle_friction(p, 1.0, 0.0) == 0.0);  // normal impact
    CHECK(impact_angle_friction(p, 1.0, std::tan(20.0 * 3.141592653589793 / 180)) == test::approx(0.2));
    CHECK(impact_angle_friction(p, 1.0, 5.0) == test::approx(0.4));
    CHECK(impact_angle_friction(p, -0.1, 0.0) == test::approx(0.4));  // grazing onset
}

TEST_CASE("stick-slip friction switches on the static limit and the velocity band") {
    FrictionParams p;
    const double mu = 0.4, Fn = 100.0;
    SUBCASE("inside the band, a holdable force sticks") {
        const FrictionForce f = stick_slip_friction(p, mu, Fn, {1e-6, 0.0}, {25.0, 0.0});
        CHECK(f.stick);
        CHECK(f.F[0] == 25.0);
    }
    SUBCASE("inside the band, beyond mu_s |Fn|, it slips against the applied force") {
        const FrictionForce f = stick_slip_friction(p, mu, Fn, {-1e-6, 0.0}, {55.0, 0.0});
        CHECK_FALSE(f.stick);
        CHECK(f.F[0] == 40.0);
    }
    SUBCASE("outside the band it is Coulomb against the slip velocity") {
        CHECK(stick_slip_friction(p, mu, Fn, {0.1, 0.0}, {1.0, 0.0}).F[0] == -40.0);
        CHECK(stick_slip_friction(p, mu, Fn, {-0.1, 0.0}, {1.0, 0.0}).F[0] == 40.0);
    }
    SUBCASE("with axial slip the kinetic force opposes the 2-D slip velocity, magnitude mu |Fn|") {
        const FrictionForce f = stick_slip_friction(p, mu, Fn, {0.03, -0.04}, {0.0, 0.0});
        CHECK_FALSE(f.stick);
        CHECK(f.F.norm() == test::approx(40.0));
        CHECK(f.F[0] == test::approx(-24.0));
        CHECK(f.F[1] == test::approx(32.0));
    }
    SUBCASE("sticking is decided on the 2-D holding force, not per component") {
        // Each component (30 N) is within mu |Fn| = 40 N, their resultant (42.4 N) is not.
        const FrictionForce f = stick_slip_friction(p, mu, Fn, {1e-6, 1e-6}, {30.0, 30.0});
        CHECK_FALSE(f.stick);
        CHECK(f.F.norm() == test::approx(40.0));
        CHECK(f.F[0] == test::approx(f.F[1]));
    }
}

TEST_CASE("Hunt-Crossley: the damping term dissipates for either sign of Xw") {
    const double K = 16e6, beta = 0.3;
    // Power delivered to the wall, -F * Xw_dot, must not be negative beyond the elastic part.
    for (double Xw : {1e-6, -1e-6})
        for (double v : {0.2, -0.2}) {
            const double damping = hunt_crossley(K, beta, Xw, v) + K * Xw;
            CHECK(damping * v <= 0.0);
        }
    CHECK(hunt_crossley(K, beta, 1e-6, 0.0) == test::approx(-16.0));
}
