// Sampling studies: Latin hypercube and Monte Carlo designs over per-parameter distributions
// (uniform, log-uniform, normal, lognormal, each optionally truncated to bounds), drawn once when
// the sweep config is read, from its seed alone: the same points whatever the ranks and threads,
// and on every platform (mt19937_64's sequence is fixed by the standard; the uniforms, the
// shuffle and the inverse normal CDF are written out here, not left to the library).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hxtube {

struct Distribution {
    std::string kind = "uniform";  // uniform, log_uniform, normal, lognormal
    double low = 0, high = 0;      // bounds (normal and lognormal: truncation, may be infinite)
    double mean = 0, std = 1;      // normal
    double median = 1, sigma_log = 1;  // lognormal: exp(N(ln median, sigma_log^2))
};

enum class SampleMethod { latin_hypercube, monte_carlo };

// samples x distributions.size() values, column j drawn from distributions[j].
std::vector<std::vector<double>> sample_design(SampleMethod method, std::int64_t samples, std::uint64_t seed,
                                               const std::vector<Distribution>& distributions);

// The standard normal's inverse CDF, to full double precision on (0, 1).
double inverse_normal_cdf(double p);

}  // namespace hxtube
