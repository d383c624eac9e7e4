// Observer: the one-sided power spectral density of a support node's y and z displacement by
// Welch's method, as a vibration engineer reads a random response: Hann-windowed segments of
// segment_s with 50 % overlap, each segment's mean removed, the periodograms averaged. The
// accepted states (uneven steps) are read on a uniform grid of sample_rate_Hz by the cubic
// Hermite through each step's end values and rates, third order like the states themselves.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <vector>

namespace hxtube {

struct SpectrumOptions {
    double segment_s = 1.0;         // the resolution is 1 / segment_s
    double sample_rate_Hz = 2000.0;  // the spectrum reaches sample_rate_Hz / 2
    // Samples per segment: segment_s x sample_rate_Hz, at least 8.
    std::int64_t segment_samples() const;
};

struct ResponseSpectrum {
    std::vector<double> frequency_Hz;        // 0, df, ..., up to the Nyquist frequency
    std::vector<double> psd_y, psd_z;        // m^2/Hz, one-sided
    std::int64_t averages = 0;               // segments averaged
    double resolution_Hz = 0;                // df
};

class ResponseSpectrumObserver {
public:
    explicit ResponseSpectrumObserver(const SpectrumOptions& o);
    // An accepted state at t of the node's displacement x and velocity v; the first one starts
    // the grid.
    void observe(double t, const Eigen::Vector2d& x, const Eigen::Vector2d& v);
    ResponseSpectrum result() const;

private:
    void push(const Eigen::Vector2d& x);
    void add_segment();

    std::int64_t n_;
    double fs_, dt_;
    std::vector<double> window_;
    double window_power_ = 0;  // sum of the window's squares
    std::vector<Eigen::Vector2d> buffer_;  // the samples of the segment being filled
    std::vector<double> sum_y_, sum_z_;    // accumulated |X_k|^2
    std::int64_t averages_ = 0;
    bool started_ = false;
    double t_prev_ = 0, t_next_ = 0;  // the last state's time, the next grid time
    Eigen::Vector2d x_prev_ = Eigen::Vector2d::Zero(), v_prev_ = Eigen::Vector2d::Zero();
};

}  // namespace hxtube
