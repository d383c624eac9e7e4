// Squeeze-film forces between a tube and a circular support hole.
// Every force is split as F = F0 - M a: F0 depends on position and velocity only, M is the
// fluid's added mass, so a stepper can treat the inertia exactly (implicitly) or lag it.
#pragma once

#include "hxtube/core/parameters.hpp"

namespace hxtube {

// Film force along the unit normal n (hole centre to tube centre) and tangent t, split into the
// position/velocity part and the added mass per direction.
struct FilmForce {
    double Fn0 = 0, Ft0 = 0;  // N
    double Mn = 0, Mt = 0;    // kg
    double normal(double an) const { return Fn0 - Mn * an; }
    double tangential(double at) const { return Ft0 - Mt * at; }
};

struct FilmGeometry {
    double R;   // hole radius, m
    double Cr;  // radial clearance, m
    double L;   // support width, m
};

// Short-length film, eq. (1), in the cancellation-free form of EQUATIONS.md: exact to rounding
// for every |e| < Cr, equal to eq. (18) at e = 0. e is signed (e < 0 means the effective centre
// lies on the -n side), which continues the formula analytically through the hole centre.
FilmForce short_film(const FilmGeometry& g, const FluidParams& f, double e, double vn, double vt,
                     bool inertia = true, ConvectiveInertia convective = ConvectiveInertia::paper);

// The share of the short film's normal squeeze force that the half of the film on the wall's
// side (within 90 degrees of n) carries, from its pressure ~ cos(theta) / h^3 at eccentricity
// eps = e / Cr: 1/2 at the centre, 1 against the wall, and share(-eps) = 1 - share(eps).
double near_half_share(double eps);

// Side-leakage factor La = 1 - tanh(x)/x of eq. (23), by series where the direct form cancels.
double side_leakage(double x);

// Finite-length film for 1-D diametral motion, eq. (23); Ft0 = Mt = 0.
FilmForce finite_film_1d(const FilmGeometry& g, const FluidParams& f, double e, double vn,
                         bool inertia = true);

// eq. (24): the factor multiplying eq. (1) in the modified short model.
double fmod_factor(double length_over_diameter, const FmodCoefficients& c);

}  // namespace hxtube
