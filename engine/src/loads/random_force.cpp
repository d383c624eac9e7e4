#include "hxtube/loads/random_force.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "hxtube/core/invariant.hpp"
#include "hxtube/core/numerics.hpp"

namespace hxtube {

namespace {

// The segment of the table holding f, or -1 outside it.
std::ptrdiff_t segment(const std::vector<double>& f, double x) {
    if (f.size() < 2 || !(x >= f.front() && x <= f.back())) return -1;
    const auto it = std::upper_bound(f.begin(), f.end(), x);
    return std::min<std::ptrdiff_t>(it - f.begin() - 1, static_cast<std::ptrdiff_t>(f.size()) - 2);
}

std::uint64_t splitmix64(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Standard normal deviates in pairs, by Box-Muller on 53-bit uniforms in (0, 1].
class Normals {
public:
    explicit Normals(std::uint64_t seed) : g_(seed) {}
    std::pair<double, double> pair() {
        const double u1 = (static_cast<double>(g_() >> 11) + 1.0) * 0x1.0p-53;
        const double u2 = static_cast<double>(g_() >> 11) * 0x1.0p-53;
        const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * std::numbers::pi * u2;
        return {r * std::cos(a), r * std::sin(a)};
    }

private:
    std::mt19937_64 g_;
};

double sampling_rate(const ForcePsd& psd) { return numerics::kRandomSamplesPerCycle * psd.frequency_Hz.back(); }

}  // namespace

double ForcePsd::operator()(double f) const {
    const std::ptrdiff_t i = segment(frequency_Hz, f);
    if (i < 0) return 0.0;
    const auto k = static_cast<std::size_t>(i);
    const double f0 = frequency_Hz[k], f1 = frequency_Hz[k + 1], s0 = N2_per_Hz[k], s1 = N2_per_Hz[k + 1];
    if (s0 <= 0 || s1 <= 0) return s0 + (s1 - s0) * (f - f0) / (f1 - f0);
    return s0 * std::pow(f / f0, std::log(s1 / s0) / std::log(f1 / f0));
}

double ForcePsd::variance() const {
    double v = 0;
    for (std::size_t k = 0; k + 1 < frequency_Hz.size(); ++k) {
        const double f0 = frequency_Hz[k], f1 = frequency_Hz[k + 1], s0 = N2_per_Hz[k], s1 = N2_per_Hz[k + 1];
        if (s0 <= 0 || s1 <= 0) { v += 0.5 * (s0 + s1) * (f1 - f0); continue; }
        // The power law s0 (f/f0)^n integrated exactly.
        const double n = std::log(s1 / s0) / std::log(f1 / f0);
        v += std::abs(n + 1) < 1e-12 ? s0 * f0 * std::log(f1 / f0) : s0 * f0 / (n + 1) * (std::pow(f1 / f0, n + 1) - 1);
    }
    return v;
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t s = seed;
    std::uint64_t mixed = splitmix64(s) ^ (stream * 0xd1b54a32d192ed03ULL);
    return splitmix64(mixed);
}

std::int64_t RandomForce::sample_count(const ForcePsd& psd, double duration_s) {
    const double needed = duration_s * sampling_rate(psd);
    std::int64_t n = 16;
    while (static_cast<double>(n) < needed && n <= numerics::kMaxRandomSamples) n *= 2;
    return n;
}

namespace {

// A realisation of the PSD from `seed`, n samples at fs.
std::vector<double> realisation(const ForcePsd& psd, std::uint64_t seed, std::int64_t n, double fs) {
    const double df = fs / static_cast<double>(n);
    // x_j = sum over 0 < k < n/2 of sqrt(S(f_k) df) (A_k cos + B_k sin)(2 pi k j / n), with A, B
    // standard normal: variance sum S df; as an inverse FFT of the Hermitian spectrum.
    std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(n));
    Normals normal(seed);
    for (std::int64_t k = 1; k < n / 2; ++k) {
        const auto [a, b] = normal.pair();
        const double amp = 0.5 * std::sqrt(psd(static_cast<double>(k) * df) * df);
        const std::complex<double> c(amp * a, -amp * b);
        spectrum[static_cast<std::size_t>(k)] = c;
        spectrum[static_cast<std::size_t>(n - k)] = std::conj(c);
    }
    std::vector<std::complex<double>> x(static_cast<std::size_t>(n));
    Eigen::FFT<double> fft;
    fft.inv(x, spectrum);  // scaled by 1/n
    std::vector<double> out(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < x.size(); ++j) out[j] = x[j].real() * static_cast<double>(n);
    return out;
}

}  // namespace

RandomForce::RandomForce(const RandomForceSpec& spec, double duration_s) : direction_(spec.direction) {
    const std::int64_t n = sample_count(spec.psd, duration_s);
    HXTUBE_INVARIANT(n <= numerics::kMaxRandomSamples, "the config bounds a random force's samples");
    const double fs = sampling_rate(spec.psd);
    dt_ = 1.0 / fs;
    auto samples = std::make_shared<std::vector<double>>(realisation(spec.psd, spec.seed, n, fs));
    if (spec.shared_weight > 0) {
        // Interpolation is linear in the samples, so the mix holds between them too.
        const std::vector<double> shared = realisation(spec.psd, spec.shared_seed, n, fs);
        const double own = std::sqrt(1.0 - spec.shared_weight), common = spec.shared_sign * std::sqrt(spec.shared_weight);
        for (std::size_t j = 0; j < shared.size(); ++j) (*samples)[j] = own * (*samples)[j] + common * shared[j];
    }
    x_ = std::move(samples);
}

double RandomForce::operator()(double t) const {
    const std::vector<double>& x = *x_;
    const auto n = static_cast<std::int64_t>(x.size());
    const auto [i, s] = sample_position(t, dt_);
    double p0, p1, p2, p3;
    if (i >= 1 && i + 2 < n) {  // inside the period: no wrapping (every evaluation but a few)
        const double* q = x.data() + i - 1;
        p0 = q[0]; p1 = q[1]; p2 = q[2]; p3 = q[3];
    } else {
        auto at = [&](std::int64_t k) { return x[static_cast<std::size_t>(periodic_index(k, n))]; };
        p0 = at(i - 1); p1 = at(i); p2 = at(i + 1); p3 = at(i + 2);
    }
    double out;
    catmull_rom(p0, p1, p2, p3, s, out);
    return out;
}

}  // namespace hxtube
