#include "hxtube/observers/response_spectrum.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hxtube/core/invariant.hpp"

namespace hxtube {

std::int64_t SpectrumOptions::segment_samples() const {
    return std::max<std::int64_t>(8, std::llround(segment_s * sample_rate_Hz));
}

ResponseSpectrumObserver::ResponseSpectrumObserver(const SpectrumOptions& o)
    : n_(o.segment_samples()), fs_(o.sample_rate_Hz), dt_(1.0 / o.sample_rate_Hz), window_(static_cast<std::size_t>(n_)),
      sum_y_(static_cast<std::size_t>(n_ / 2 + 1), 0.0), sum_z_(static_cast<std::size_t>(n_ / 2 + 1), 0.0) {
    HXTUBE_INVARIANT(o.sample_rate_Hz > 0 && o.segment_s > 0, "a spectrum needs a sample rate and a segment");
    // The periodic Hann window, whose half-overlapped copies sum to a constant.
    for (std::int64_t i = 0; i < n_; ++i) {
        const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n_));
        window_[static_cast<std::size_t>(i)] = w;
        window_power_ += w * w;
    }
    buffer_.reserve(static_cast<std::size_t>(n_));
}

void ResponseSpectrumObserver::observe(double t, const Eigen::Vector2d& x, const Eigen::Vector2d& v) {
    if (!started_) {
        started_ = true;
        t_next_ = t;
    }
    const double h = t - t_prev_;
    while (t_next_ <= t && h >= 0) {
        if (t_next_ == t || h == 0) {
            push(x);
        } else {
            // The cubic Hermite on [t_prev, t] through the end values and rates.
            const double s = (t_next_ - t_prev_) / h, s2 = s * s, s3 = s2 * s;
            push((2 * s3 - 3 * s2 + 1) * x_prev_ + (s3 - 2 * s2 + s) * h * v_prev_ + (-2 * s3 + 3 * s2) * x +
                 (s3 - s2) * h * v);
        }
        t_next_ += dt_;
    }
    t_prev_ = t;
    x_prev_ = x;
    v_prev_ = v;
}

void ResponseSpectrumObserver::push(const Eigen::Vector2d& x) {
    buffer_.push_back(x);
    if (static_cast<std::int64_t>(buffer_.size()) == n_) {
        add_segment();
        buffer_.erase(buffer_.begin(), buffer_.begin() + n_ / 2);
    }
}

void ResponseSpectrumObserver::add_segment() {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& x : buffer_) mean += x;
    mean /= static_cast<double>(n_);
    Eigen::FFT<double> fft;
    std::vector<double> seg(static_cast<std::size_t>(n_));
    std::vector<std::complex<double>> X;
    for (int c = 0; c < 2; ++c) {
        for (std::size_t i = 0; i < seg.size(); ++i) seg[i] = (buffer_[i][c] - mean[c]) * window_[i];
        fft.fwd(X, seg);
        std::vector<double>& sum = c == 0 ? sum_y_ : sum_z_;
        for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += std::norm(X[k]);
    }
    ++averages_;
}

ResponseSpectrum ResponseSpectrumObserver::result() const {
    ResponseSpectrum r;
    r.averages = averages_;
    const double fs = fs_;
    r.resolution_Hz = fs / static_cast<double>(n_);
    if (averages_ == 0) return r;
    const std::size_t bins = sum_y_.size();
    for (std::size_t k = 0; k < bins; ++k) {
        // One-sided: every bin but 0 and Nyquist (n even) carries its negative frequency's power.
        const bool single = k == 0 || (n_ % 2 == 0 && k == bins - 1);
        const double scale = (single ? 1.0 : 2.0) / (fs * window_power_ * static_cast<double>(averages_));
        r.frequency_Hz.push_back(static_cast<double>(k) * r.resolution_Hz);
        r.psd_y.push_back(sum_y_[k] * scale);
        r.psd_z.push_back(sum_z_[k] * scale);
    }
    return r;
}

}  // namespace hxtube
