// A stationary Gaussian random force with a given one-sided power spectral density: the
// turbulence buffeting of a tube in cross flow (docs/RANDOM.md).
//
// Synthesised once per run by the spectral representation on an FFT grid (Shinozuka's method
// with Gaussian rather than fixed amplitudes, so that the process is Gaussian, not only in the
// limit of many lines): period at least the run, so that nothing repeats inside it; sampled at
// kRandomSamplesPerCycle per cycle of the highest frequency and read between samples by a
// periodic cubic Hermite (Catmull-Rom) interpolant, continuous with its slope, so that the
// adaptive integrator meets no jumps. Reproducible from its seed on every platform: the
// normal deviates come from std::mt19937_64 (fully specified) by Box-Muller, not from
// std::normal_distribution (whose algorithm the standard leaves open).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace hxtube {

// S_F(f) in N^2/Hz, one-sided, by log-log interpolation between the table's points and zero
// outside them. Frequencies strictly increasing and positive, densities non-negative (a zero
// density interpolates linearly to its neighbours, log-log being undefined there).
struct ForcePsd {
    std::vector<double> frequency_Hz, N2_per_Hz;

    double operator()(double f) const;
    // The integral of S_F over the table (N^2): the force's variance.
    double variance() const;
};

// A seed for stream `stream` of `seed` (a sweep point's identity, an entry's index) such that
// neighbouring streams are unrelated: splitmix64 of the two mixed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

struct RandomForceSpec {
    int direction = 1;  // 0: y, 1: z
    ForcePsd psd;
    std::uint64_t seed = 0;
    // A part shared with another force: F = sqrt(1 - w) X(seed) + sign sqrt(w) X(shared_seed),
    // X independent realisations of the PSD. Two forces sharing one with weights w and signs
    // s1, s2 have the PSD each and the correlation s1 s2 w at every frequency (coherence w^2).
    double shared_weight = 0;
    double shared_sign = 1;
    std::uint64_t shared_seed = 0;

    // The same force's stream `stream` (a sweep point, a span's process): both seeds derived.
    RandomForceSpec reseeded(std::uint64_t stream) const {
        RandomForceSpec r = *this;
        r.seed = derive_seed(seed, stream);
        r.shared_seed = derive_seed(shared_seed, stream);
        return r;
    }
};

// Where time t falls in a series sampled every dt: sample i and the fraction s in [0, 1) of the
// way to the next.
struct SamplePosition {
    std::int64_t i;
    double s;
};
inline SamplePosition sample_position(double t, double dt) {
    const double u = t / dt, fl = std::floor(u);
    return {static_cast<std::int64_t>(fl), u - fl};
}

// The cubic Hermite (Catmull-Rom) interpolant between p1 and p2 at fraction s, from the
// samples either side: continuous with its slope. Linear in the samples, so it serves a scalar
// series and a vector one (Eigen columns) alike.
template <class T, class Out>
void catmull_rom(const T& p0, const T& p1, const T& p2, const T& p3, double s, Out& out) {
    out = p1 + 0.5 * s * (p2 - p0 + s * (2 * p0 - 5 * p1 + 4 * p2 - p3 + s * (3 * (p1 - p2) + p3 - p0)));
}

// Sample k of a periodic series of n.
inline std::int64_t periodic_index(std::int64_t k, std::int64_t n) { return ((k % n) + n) % n; }

class RandomForce {
public:
    // A realisation covering [0, duration_s] without repetition.
    RandomForce(const RandomForceSpec& spec, double duration_s);

    double operator()(double t) const;
    int direction() const { return direction_; }
    double sample_interval_s() const { return dt_; }
    double period_s() const { return dt_ * static_cast<double>(x_->size()); }
    const std::vector<double>& samples() const { return *x_; }

    // The samples a realisation of `spec` over `duration_s` needs (a config checks it first).
    static std::int64_t sample_count(const ForcePsd& psd, double duration_s);

private:
    int direction_;
    double dt_;
    std::shared_ptr<const std::vector<double>> x_;  // shared: systems are copied, the series is not
};

}  // namespace hxtube
