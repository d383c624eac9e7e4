#include "hxtube/analyses/half_power.hpp"

#include <tuple>

namespace hxtube {

std::pair<double, double> parabola_vertex(const double x[3], const double y[3]) {
    const double d = (x[0] - x[1]) * (x[0] - x[2]) * (x[1] - x[2]);
    const double a = (x[2] * (y[1] - y[0]) + x[1] * (y[0] - y[2]) + x[0] * (y[2] - y[1])) / d;
    const double b = (x[2] * x[2] * (y[0] - y[1]) + x[1] * x[1] * (y[2] - y[0]) + x[0] * x[0] * (y[1] - y[2])) / d;
    if (!(a < 0)) return {NAN, NAN};
    const double c = y[1] - a * x[1] * x[1] - b * x[1];
    const double xv = -b / (2 * a);
    return {xv, c - b * b / (4 * a)};
}

std::size_t highest(const ResponseCurve& c) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < c.size(); ++i)
        if (c.amplitude_m[i] > c.amplitude_m[k]) k = i;
    return k;
}

std::optional<std::pair<double, double>> vertex_at(const ResponseCurve& c, std::size_t k) {
    if (k == 0 || k + 1 >= c.size()) return std::nullopt;
    const double* f = &c.f_Hz[k - 1];
    const auto [fv, yv] = parabola_vertex(f, &c.amplitude_m[k - 1]);
    if (!(fv > f[0] && fv < f[2])) return std::nullopt;
    return std::pair{fv, yv};
}

double half_power_level(double peak_amplitude_m) { return peak_amplitude_m / std::sqrt(2.0); }

std::optional<std::size_t> half_power_interval(const ResponseCurve& c, std::size_t k, double level, bool below) {
    if (below) {
        for (std::size_t i = k; i > 0; --i)
            if (c.amplitude_m[i - 1] <= level) return i - 1;
    } else {
        for (std::size_t i = k; i + 1 < c.size(); ++i)
            if (c.amplitude_m[i + 1] <= level) return i;
    }
    return std::nullopt;
}

Crossing crossing(const ResponseCurve& c, std::size_t j, double level) {
    const double a = c.amplitude_m[j], b = c.amplitude_m[j + 1];
    const double w = (level - a) / (b - a);
    return {w, c.f_Hz[j] + w * (c.f_Hz[j + 1] - c.f_Hz[j])};
}

void set_damping_ratio(HalfPower& h) {
    if (std::isnan(h.low_Hz)) h.status = "half-power point below the band";
    else if (std::isnan(h.high_Hz)) h.status = "half-power point above the band";
    else h.zeta = (h.high_Hz - h.low_Hz) / (2.0 * h.resonant_frequency_Hz);
}

HalfPower half_power_of(const ResponseCurve& c) {
    HalfPower h;
    if (c.size() < kHalfPowerMinPoints) {
        h.status = "too few frequencies";
        return h;
    }
    const std::size_t k = highest(c);
    h.resonant_frequency_Hz = c.f_Hz[k];
    h.peak_amplitude_m = c.amplitude_m[k];
    if (const auto v = vertex_at(c, k)) std::tie(h.resonant_frequency_Hz, h.peak_amplitude_m) = *v;
    const double level = half_power_level(h.peak_amplitude_m);
    if (const auto j = half_power_interval(c, k, level, true)) h.low_Hz = crossing(c, *j, level).f_Hz;
    if (const auto j = half_power_interval(c, k, level, false)) h.high_Hz = crossing(c, *j, level).f_Hz;
    set_damping_ratio(h);
    return h;
}

}  // namespace hxtube
