// Physical parameters of one loose support and the fluid in its clearance (SI units).
// Defaults are the paper's Section 5 values; docs/MODEL.md, CONTACT.md and SCHEMES.md name every open choice.
#pragma once

#include <cmath>
#include <numbers>

namespace hxtube {

// Which squeeze-film formula supplies the film force in 2-D motion.
enum class FilmModel {
    short_length,          // eq. (1), Lu & Rogers' short-length film
    short_length_modified  // eq. (1) times F_mod, eq. (24)
};

// Tangential film force in the full-contact zone (h <= hs): the paper freezes it at e = Cr - hs
// (eq. 13), which makes it jump when the gap crosses hs; we default to evaluating it at the
// contact's effective position, as in the transition zone, so it is continuous.
enum class ContactTangentialFilm { continuous, paper_frozen };

// Which gap places a contact in the transition or full-contact zone and sets p (eq. 12). The
// paper's criteria use hx, which eq. (14) pins at hr + hs during contact. "film" reads hx from
// the film balance eq. (9) carried on through the contact (p rises from 0 at entry and returns
// to 0 at exit); "geometric" uses h = Cr - e, which a fast impact crosses before the film
// lets go, so the whole friction force appears in one step.
enum class ContactZoneGap { film, geometric };

// When a contact ends (docs/CONTACT.md, zones). "film_balance": when the film balance carried
// through the contact holds the wall clear of the asperities again (the entry test read
// backwards). "unloaded": when the asperities stop pressing (the Hunt-Crossley force is no
// longer compressive), the film then starting from the wall where the contact left it, at zero
// squeeze rate.
enum class ContactExit { film_balance, unloaded };

// The support's shape. A circular drilled hole confines the tube in every direction; a pair of
// flat bars (anti-vibration bars) at +-Cr from the centred tube confines it along one normal
// only. The paper computes no squeeze film for non-circular supports, so flat bars are dry.
enum class SupportGeometry { circular, flat_bar, trefoil, quatrefoil };

struct FmodCoefficients {
    double b = 0.0037;  // eq. (24), linear coefficient of L/D
    double c = 0.43;    // eq. (24), quadratic coefficient of L/D
};

struct FrictionParams {
    double mu0 = 0.4;                   // plateau kinetic coefficient, eq. (4)
    double full_angle_deg = 40.0;       // impact angle where mu_k reaches mu0, eq. (4)
    double static_over_kinetic = 1.0;   // mu_s / mu_k; not in the paper (docs/CONTACT.md)
    double stick_velocity_m_per_s = 1e-4;  // v_c of the Karnopp band; not in the paper
};

struct SupportParams {
    double hole_diameter_m = 15.9e-3;   // D
    double clearance_m = 0.19e-3;       // Cr = R - r
    double length_over_diameter = 0.5;  // L/D
    double inclination_deg = 0.05;      // alpha, eq. (10)
    double roughness_m = 3e-6;          // hr, summed r.m.s. roughness
    double K_N_per_m = 16e6;            // combined contact stiffness
    double beta_s_per_m = 0.3;          // Hunt-Crossley damping, eq. (2)
    double operating_pressure_Pa = 101325.0;  // P_oper, eq. (15); not in the paper
    double vapour_pressure_Pa = 2339.0;       // P_vap of water at 20 C, eq. (15)
    FrictionParams friction;
    ContactTangentialFilm contact_tangential_film = ContactTangentialFilm::continuous;
    ContactZoneGap contact_zone_gap = ContactZoneGap::film;
    ContactExit contact_exit = ContactExit::film_balance;
    SupportGeometry geometry = SupportGeometry::circular;
    bool wet = true;                    // false: no squeeze film (contact and friction only)
    double bar_normal_deg = 0.0;        // flat bars: their normal's angle from Y toward Z

    // For flat bars D is read as the tube diameter plus 2 Cr, so R() - Cr is the tube radius for
    // every geometry.
    double R() const { return 0.5 * hole_diameter_m; }
    double L() const { return length_over_diameter * hole_diameter_m; }
    double tube_radius() const { return R() - clearance_m; }
    double hs() const { return 0.5 * L() * std::tan(inclination_deg * std::numbers::pi / 180.0); }
    double hr() const { return roughness_m; }
    // eq. (15): a pi film at cavitation pressure over the whole negative-pressure half.
    double max_suction_N() const {
        return 2.0 * (operating_pressure_Pa - vapour_pressure_Pa) * tube_radius() * L();
    }
};

struct FluidParams {
    double density_kg_per_m3 = 1000.0;
    double viscosity_Pa_s = 1e-3;
};

// The velocity-squared (centripetal, convective, Coriolis) inertia terms of eq. (1). "paper":
// as printed, 1.8 times those that the fluid's kinetic energy 1/2 v^T M_f(e) v gives by
// Lagrange's equations, so the film makes energy when the tube leaves the wall (docs/MODEL.md,
// "fluid inertia and energy"). "lagrangian": those terms, with which the film's inertia neither
// makes nor takes energy.
enum class ConvectiveInertia { paper, lagrangian };

struct FilmParams {
    FilmModel model = FilmModel::short_length;
    bool inertia = true;  // false keeps only the viscous term (Fig. 6, dashed curve)
    ConvectiveInertia convective_inertia = ConvectiveInertia::paper;
    FmodCoefficients fmod;
};

}  // namespace hxtube
