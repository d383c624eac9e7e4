#include "run/sample_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace hxtube {

namespace {

// A uniform on (0, 1) from the top 53 bits (never 0 or 1: every inverse CDF is finite there).
double uniform(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1p-53; }

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// The value at probability u in (0, 1) of the distribution, truncated to its bounds.
double quantile(const Distribution& d, double u) {
    if (d.kind == "uniform") return d.low + u * (d.high - d.low);
    if (d.kind == "log_uniform") return d.low * std::pow(d.high / d.low, u);
    // Normal in x (normal) or in ln x (lognormal), truncated: u maps into [F(low), F(high)].
    const bool log = d.kind == "lognormal";
    const double mu = log ? std::log(d.median) : d.mean, sigma = log ? d.sigma_log : d.std;
    auto z = [&](double bound) { return ((log ? std::log(bound) : bound) - mu) / sigma; };
    const double lo = std::isfinite(d.low) && (!log || d.low > 0) ? normal_cdf(z(d.low)) : 0.0;
    const double hi = std::isfinite(d.high) ? normal_cdf(z(d.high)) : 1.0;
    const double x = mu + sigma * inverse_normal_cdf(lo + u * (hi - lo));
    return log ? std::exp(x) : x;
}

}  // namespace

double inverse_normal_cdf(double p) {
    if (!(p > 0 && p < 1)) return p == 0 ? -std::numeric_limits<double>::infinity()
                                         : p == 1 ? std::numeric_limits<double>::infinity() : NAN;
    // Acklam's rational approximation (relative error 1.15e-9), then one Halley step on erfc,
    // which brings it to rounding.
    static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                   1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                   6.680131188771972e+01, -1.328068155288572e+01};
    static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                   3.754408661907416e+00};
    constexpr double p_low = 0.02425;
    double x;
    if (p < p_low || p > 1 - p_low) {
        const double q = std::sqrt(-2 * std::log(p < p_low ? p : 1 - p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        if (p > 1 - p_low) x = -x;
    } else {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
    const double e = normal_cdf(x) - p;
    const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

std::vector<std::vector<double>> sample_design(SampleMethod method, std::int64_t samples, std::uint64_t seed,
                                               const std::vector<Distribution>& distributions) {
    std::mt19937_64 rng(seed);
    const auto n = static_cast<std::size_t>(samples);
    std::vector<std::vector<double>> columns;
    for (const Distribution& dist : distributions) {
        std::vector<double> u(n);
        if (method == SampleMethod::monte_carlo) {
            for (double& x : u) x = uniform(rng);
        } else {
            // One sample in each of n equal strata of probability, the strata in random order
            // (Fisher-Yates) for each parameter independently.
            std::vector<std::size_t> stratum(n);
            for (std::size_t i = 0; i < n; ++i) stratum[i] = i;
            for (std::size_t i = n; i-- > 1;) std::swap(stratum[i], stratum[rng() % (i + 1)]);
            for (std::size_t i = 0; i < n; ++i) u[i] = (static_cast<double>(stratum[i]) + uniform(rng)) / static_cast<double>(n);
        }
        std::vector<double> column;
        // (n - 1 + U) / n may round up to 1, where a normal's quantile is infinite.
        for (double x : u) column.push_back(quantile(dist, std::min(x, std::nextafter(1.0, 0.0))));
        columns.push_back(std::move(column));
    }
    return columns;
}

}  // namespace hxtube
