#include "hxtube/physics/squeeze_film.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hxtube {

namespace {
using std::numbers::pi;
// Below this x the direct 1 - tanh(x)/x loses more than 3 digits; the series (to x^10) is exact
// to rounding there.
constexpr double kSeriesBelow = 0.1;
}  // namespace

FilmForce short_film(const FilmGeometry& g, const FluidParams& f, double e, double vn, double vt,
                     bool inertia, ConvectiveInertia convective) {
    const double Cr = g.Cr, A = g.L * g.L * g.L * g.R;
    const double eps = e / Cr;
    const double gamma = std::sqrt((1.0 - eps) * (1.0 + eps));  // accurate near |eps| = 1
    const double g3 = gamma * gamma * gamma;
    const double Cr3 = Cr * Cr * Cr;
    const double visc = f.viscosity_Pa_s * pi * A / Cr3;
    FilmForce F;
    F.Fn0 = -visc * (1.0 + 2.0 * eps * eps) * vn / (g3 * gamma * gamma);
    F.Ft0 = -visc * vt / g3;
    if (!inertia || f.density_kg_per_m3 == 0.0) return F;
    const double rho = f.density_kg_per_m3, opg = 1.0 + gamma;
    F.Mn = rho * pi * A / (6.0 * Cr * gamma * opg);
    F.Mt = rho * pi * A / (6.0 * Cr * opg);
    // Centripetal and convective (normal), Coriolis (tangential): the terms left after the
    // 1/eps factors cancel exactly against the (v_n, v_t, a_n, a_t) kinematics. Eq. (1) has
    // the factors 0.9, 3/20 and 1.8; Lagrange's equations for T = (Mn v_n^2 + Mt v_t^2)/2 give
    // the same three terms with 0.5, 1/12 and 1.0 (-Mn'/2 v_n^2, (Mt'/2 + (Mt - Mn)/e) v_t^2,
    // -Mt' v_n v_t): eq. (1)'s are 1.8 times theirs.
    const bool lagrange = convective == ConvectiveInertia::lagrangian;
    const double centripetal = lagrange ? 0.5 : 0.9, coriolis = lagrange ? 1.0 : 1.8;
    // (3/20 as a ratio, as before, so that eq. (1)'s runs stay the same to the bit.)
    const double conv_num = lagrange ? 1.0 : 3.0, conv_den = lagrange ? 12.0 : 20.0;
    F.Fn0 -= F.Mn * centripetal * e * vt * vt / (Cr * Cr * opg) +
             rho * conv_num * pi * A * e * (1.0 + 2.0 * gamma) * vn * vn / (conv_den * Cr3 * opg * opg * g3);
    F.Ft0 -= F.Mt * coriolis * e * vn * vt / (Cr * Cr * gamma * opg);
    return F;
}

double near_half_share(double eps) {
    // Half the integral of cos^2/(1 + a cos)^3 over |theta| < pi/2 is d^2/da^2 of
    // arccos(a) / sqrt(1 - a^2); at a = -eps and over the sum of both halves it gives this.
    const double x = std::clamp(eps, -1.0, 1.0), q = 1.0 + 2.0 * x * x;
    const double odd = (std::asin(x) * q + 3.0 * x * std::sqrt((1.0 - x) * (1.0 + x))) / (pi * q);
    return std::clamp(0.5 + odd, 0.0, 1.0);
}

double side_leakage(double x) {
    if (std::abs(x) >= kSeriesBelow) return 1.0 - std::tanh(x) / x;
    // tanh(x)/x = 1 - x^2/3 + 2x^4/15 - 17x^6/315 + 62x^8/2835 - 1382x^10/155925
    //             + 21844x^12/6081075 - ...: below kSeriesBelow the first omitted term is under
    // 5e-15 of the sum, less than the direct form's cancellation error where they meet.
    const double x2 = x * x;
    return x2 * (1.0 / 3 -
                 x2 * (2.0 / 15 - x2 * (17.0 / 315 - x2 * (62.0 / 2835 - x2 * (1382.0 / 155925 - x2 * 21844.0 / 6081075)))));
}

FilmForce finite_film_1d(const FilmGeometry& g, const FluidParams& f, double e, double vn,
                         bool inertia) {
    const double Cr = g.Cr, LD = g.L / (2.0 * g.R), LR3 = g.L * g.R * g.R * g.R;
    const double eps = e / Cr;
    const double gamma = std::sqrt((1.0 - eps) * (1.0 + eps));
    const double opg = 1.0 + gamma, g3 = gamma * gamma * gamma;
    const double Cr3 = Cr * Cr * Cr;
    // lambda3 with 2g^3 - 2 + 3eps^2 = eps^4 (1+2g)/(1+g)^2 and (1-g)^2 = eps^4/(1+g)^2.
    const double lambda1 = std::sqrt(1.0 + 2.0 * eps * eps) / gamma;
    const double lambda2 = 1.0 / std::sqrt(gamma);
    const double lambda3 = std::sqrt(9.0 * (1.0 + 2.0 * gamma) / (8.0 * gamma * gamma));
    FilmForce F;
    F.Fn0 = -f.viscosity_Pa_s * LR3 * side_leakage(lambda1 * LD) * 12.0 * pi * vn / (Cr3 * g3);
    if (!inertia || f.density_kg_per_m3 == 0.0) return F;
    const double rho = f.density_kg_per_m3;
    F.Mn = rho * LR3 * side_leakage(lambda2 * LD) * 2.0 * pi / (Cr * opg);
    F.Fn0 -= rho * LR3 * side_leakage(lambda3 * LD) * 8.0 * pi * e * vn * vn /
             (5.0 * Cr3 * gamma * opg * opg);
    return F;
}

double fmod_factor(double LD, const FmodCoefficients& c) { return 1.0 / (1.0 + c.b * LD + c.c * LD * LD); }

}  // namespace hxtube
