// A harmonic force at one node of the tube, switched on for a window.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "hxtube/loads/load.hpp"

namespace hxtube {

struct Harmonic {
    enum class Waveform { sine, cosine };
    int direction = 1;             // 0: y, 1: z
    double amplitude_N = 0;
    double frequency_Hz = 0;
    double phase_rad = 0;
    Waveform waveform = Waveform::sine;
    double start_s = 0;
    double duration_s = std::numeric_limits<double>::infinity();

    double operator()(double t) const {
        if (t < start_s || t > start_s + duration_s) return 0.0;
        const double arg = 2.0 * std::numbers::pi * frequency_Hz * (t - start_s) + phase_rad;
        return amplitude_N * (waveform == Waveform::sine ? std::sin(arg) : std::cos(arg));
    }
};

class HarmonicLoad final : public Load {
public:
    HarmonicLoad(const Harmonic& h, int node = 0) : h_(h), node_(node) {}

    const Harmonic& harmonic() const { return h_; }
    Harmonic& harmonic() { return h_; }
    int node() const { return node_; }
    // Switched on for a window or not, it leaves a periodic steady state (its own, or rest).
    bool periodic() const override { return true; }
    bool acts_in(int direction) const override { return h_.direction == direction && h_.amplitude_N != 0; }
    std::shared_ptr<const Load> reseeded(std::uint64_t) const override { return std::make_shared<HarmonicLoad>(*this); }
    std::unique_ptr<AppliedLoad> apply(const LoadTarget& tube, double duration_s) const override;

private:
    Harmonic h_;
    int node_;
};

// Load `index` of the list as a harmonic, or null where there is none or it is another kind.
const HarmonicLoad* harmonic_at(const Loads& loads, int index);
// Load `index`'s harmonic; throws std::out_of_range where it is not one.
const Harmonic& harmonic(const Loads& loads, int index);
// The loads with harmonic `index` at frequency f (a stepped sine's next step).
Loads at_frequency(Loads loads, int index, double frequency_Hz);

}  // namespace hxtube
