// The equivalent damping ratio of a frequency response from its half-power points, the paper's
// eq. (22): zeta = (f_high - f_low) / (2 f_res), f_low and f_high the frequencies either side of
// the resonance f_res at which the amplitude has fallen to the peak's 1/sqrt(2). One definition
// for both methods: the stepped sine reads it off its measured curve (half_power_of), shooting
// refines the same steps with new orbits on its branch (frequency_continuation.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hxtube {

// A response at increasing frequencies: the points a sweep follows.
struct ResponseCurve {
    std::vector<double> f_Hz, amplitude_m;
    void add(double f, double amplitude) {
        f_Hz.push_back(f);
        amplitude_m.push_back(amplitude);
    }
    std::size_t size() const { return f_Hz.size(); }
};

struct HalfPower {
    double resonant_frequency_Hz = NAN, peak_amplitude_m = NAN;
    double low_Hz = NAN, high_Hz = NAN, zeta = NAN;
    std::string status = "ok";  // or why zeta is not measurable
};

// The fewest points that can hold a resonance between two neighbours.
inline constexpr std::size_t kHalfPowerMinPoints = 3;

// Vertex of the parabola through three points (x_i, y_i): its abscissa and value (NaN when the
// points are not concave). The resonance between samples, and shooting's folds.
std::pair<double, double> parabola_vertex(const double x[3], const double y[3]);

// The first of the largest amplitudes.
std::size_t highest(const ResponseCurve& c);

// The vertex of the parabola through point k and its neighbours (frequency, amplitude), where it
// lies strictly between the neighbours; none at an end of the curve or outside.
std::optional<std::pair<double, double>> vertex_at(const ResponseCurve& c, std::size_t k);

// The amplitude at the half-power points.
double half_power_level(double peak_amplitude_m);

// Walking from the peak at k down in frequency (`below`) or up: the first neighbours j, j + 1
// whose farther one from the peak is at or under `level`; none where the curve stays above it
// to its end (the half-power point lies outside the band).
std::optional<std::size_t> half_power_interval(const ResponseCurve& c, std::size_t k, double level, bool below);

// Where the line through points j and j + 1 reaches `level`: the fraction of the way from j and
// the frequency there.
struct Crossing {
    double w, f_Hz;
};
Crossing crossing(const ResponseCurve& c, std::size_t j, double level);

// zeta from h's resonance and half-power points; where one is missing, the status says which.
void set_damping_ratio(HalfPower& h);

// eq. (22) on a sampled curve: the resonance by the parabola through the highest point and its
// neighbours, the half-power points by linear interpolation.
HalfPower half_power_of(const ResponseCurve& c);

}  // namespace hxtube
