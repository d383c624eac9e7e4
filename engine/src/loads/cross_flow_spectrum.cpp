#include "hxtube/loads/cross_flow_spectrum.hpp"

#include <algorithm>
#include <cmath>

namespace hxtube {

CrossFlowSpectrum CrossFlowSpectrum::reynolds_model(double re) {
    // code_aster's coesp1: Phi0 (in units of 1.3e-4) rises with Re between two plateaus;
    // the damping-like eps and the slope beta step at Re 3.5e4 and 5.5e4.
    CrossFlowSpectrum s;
    s.model = Model::reynolds;
    double p;
    if (re <= 1.5e4) p = 2.1808;
    else if (re <= 5.0e4)
        p = 20.42 + re * (-14.00e-4 + re * (-9.81e-8 + re * (11.97e-12 + re * (-35.95e-17 + re * 34.69e-22))));
    else p = 38.6075;
    s.phi0 = p * 1.3e-4;
    if (re <= 3.5e4) { s.eps = 0.7; s.beta = 3.0; }
    else if (re > 5.5e4) { s.eps = 0.6; s.beta = 4.0; }
    else { s.eps = 0.3; s.beta = 4.0; }
    s.f_rc = 0.2;
    return s;
}

CrossFlowSpectrum CrossFlowSpectrum::knee_model() { return {}; }

CrossFlowSpectrum CrossFlowSpectrum::two_slopes_model() {
    CrossFlowSpectrum s;
    s.model = Model::two_slopes;
    // Continuous at f_rc with these values: 5e-3 0.2^-0.5 = 4e-5 0.2^-3.5 = 0.01118.
    s.f_rc = 0.2;
    s.phi0 = 5.0e-3;
    s.beta = 0.5;
    s.phi0_high = 4.0e-5;
    s.beta_high = 3.5;
    return s;
}

double CrossFlowSpectrum::operator()(double f_r) const {
    switch (model) {
    case Model::reynolds: {
        const double s = std::pow(f_r / f_rc, 0.5 * beta);
        return phi0 / ((1 - s) * (1 - s) + 4 * eps * eps * s);
    }
    case Model::knee: return phi0 / (1 + std::pow(f_r / f_rc, beta));
    case Model::two_slopes:
        return f_r <= f_rc ? phi0 * std::pow(f_r, -beta) : phi0_high * std::pow(f_r, -beta_high);
    }
    return 0;
}

double CrossFlow::line_load_psd(double f) const {
    const double V = std::abs(gap_velocity_m_per_s), D = tube_diameter_m;
    const double q = 0.5 * density_kg_per_m3 * V * V * D;  // the dynamic load a unit length
    // Phi per unit reduced frequency: per hertz it is Phi D / V; one-sided, twice the two-sided.
    return 2 * q * q * (D / V) * spectrum(f * D / V);
}

ForcePsd line_load_table(const CrossFlow& flow, double f_lo, double f_hi) {
    const double decades = std::log10(f_hi / f_lo);
    const int n = std::max(2, static_cast<int>(std::ceil(decades * kCrossFlowPointsPerDecade)) + 1);
    std::vector<double> f;
    for (int i = 0; i < n; ++i)  // the ends exactly, so that the band is the one asked for
        f.push_back(i == 0 ? f_lo : i == n - 1 ? f_hi : f_lo * std::pow(f_hi / f_lo, static_cast<double>(i) / (n - 1)));
    // Log-log interpolation across a jump of slope errs by its size times the point spacing.
    const double kink = flow.spectrum.kink() * std::abs(flow.gap_velocity_m_per_s) / flow.tube_diameter_m;
    if (kink > f_lo && kink < f_hi) {
        const auto at = std::lower_bound(f.begin(), f.end(), kink);
        if (*at != kink) f.insert(at, kink);
    }
    ForcePsd psd;
    psd.frequency_Hz = f;
    for (const double x : f) psd.N2_per_Hz.push_back(flow.line_load_psd(x));
    return psd;
}

double correlated_length_squared(double L, double lambda) {
    const double u = L / lambda;
    // 2 lambda^2 (u - 1 + e^-u); its series where the bracket cancels.
    const double bracket = u < 1e-3 ? u * u * (0.5 - u * (1.0 / 6 - u / 24)) : u - 1 + std::exp(-u);
    return 2 * lambda * lambda * bracket;
}

}  // namespace hxtube
