// The turbulence buffeting of a tube in a bundle under cross flow, from the flow's parameters:
// code_aster's "correlation length" spectra (EDF R&D; DEFI_SPEC_TURB, SPEC_LONG_COR_1..3;
// docs/RANDOM.md "Named cross-flow spectra" gives the formulas, the source and the conventions).
//
// The line load q(x, t) on the tube has the cross-spectrum
//   S_q(x1, x2, f) = 2 (rho V^2 D / 2)^2 (D / V) Phi(f D / V) exp(-|x1 - x2| / lambda)
// one-sided in f (code_aster's Phi is two-sided: hence the 2), with Phi a dimensionless density
// per unit reduced frequency f_r = f D / V, V the gap velocity, D the tube's diameter.
#pragma once

#include "hxtube/loads/random_force.hpp"

namespace hxtube {

// Phi(f_r), one of code_aster's models with its default coefficients (or the user's).
struct CrossFlowSpectrum {
    enum class Model {
        reynolds,    // SPEC_LONG_COR_1: Phi0 / ((1 - s)^2 + 4 eps^2 s), s = (f_r / f_rc)^(beta/2),
                     // its coefficients by Reynolds number
        knee,        // SPEC_LONG_COR_2: Phi0 / (1 + (f_r / f_rc)^beta)
        two_slopes,  // SPEC_LONG_COR_3: Phi0 f_r^-beta below f_rc, Phi0_high f_r^-beta_high above
    };
    Model model = Model::knee;
    double f_rc = 0.1, phi0 = 1.5e-3, beta = 2.7;
    double eps = 0;                              // reynolds only
    double phi0_high = 0, beta_high = 0;         // two_slopes only

    // code_aster's coefficients (spect1.F90, coesp1.F90; U4.44.31 for the defaults).
    static CrossFlowSpectrum reynolds_model(double reynolds_number);
    static CrossFlowSpectrum knee_model();
    static CrossFlowSpectrum two_slopes_model();

    // The two-sided density per unit reduced frequency at f_r > 0.
    double operator()(double f_r) const;
    // The reduced frequency where the slope jumps (two_slopes), else 0: a table needs a point there.
    double kink() const { return model == Model::two_slopes ? f_rc : 0.0; }
};

struct CrossFlow {
    CrossFlowSpectrum spectrum;
    double gap_velocity_m_per_s = 1;
    double density_kg_per_m3 = 1000;
    double tube_diameter_m = 15.88e-3;

    // The one-sided PSD of the force per unit length at f, (N/m)^2/Hz.
    double line_load_psd(double f_Hz) const;
};

// line_load_psd as a table over [f_lo, f_hi] (log-spaced, kCrossFlowPointsPerDecade a decade,
// the ends and the spectrum's kink included), for the synthesis: log-log interpolation of it is
// the spectrum within 1e-3 in every model with code_aster's coefficients.
ForcePsd line_load_table(const CrossFlow& flow, double f_lo_Hz, double f_hi_Hz);
inline constexpr int kCrossFlowPointsPerDecade = 200;

// The double integral of exp(-|x1 - x2| / lambda) over [0, L]^2 (m^2): the PSD of the resultant
// of a line load over a length L over the line load's. L^2 when lambda >> L (coherent), 2 lambda L
// when lambda << L (independent stretches).
double correlated_length_squared(double length_m, double correlation_length_m);

}  // namespace hxtube
