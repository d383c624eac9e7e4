#include "hxtube/loads/harmonic_load.hpp"

#include <stdexcept>
#include <string>

namespace hxtube {

std::unique_ptr<AppliedLoad> HarmonicLoad::apply(const LoadTarget& tube, double) const {
    return std::make_unique<AppliedNodalForce<Harmonic>>(h_, tube.column(node_, h_.direction));
}

const HarmonicLoad* harmonic_at(const Loads& loads, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= loads.size()) return nullptr;
    return dynamic_cast<const HarmonicLoad*>(loads[static_cast<std::size_t>(index)].get());
}

const Harmonic& harmonic(const Loads& loads, int index) {
    const HarmonicLoad* h = harmonic_at(loads, index);
    if (!h) throw std::out_of_range("excitation " + std::to_string(index) + " is not a harmonic");
    return h->harmonic();
}

Loads at_frequency(Loads loads, int index, double frequency_Hz) {
    const HarmonicLoad* h = harmonic_at(loads, index);
    if (!h) throw std::out_of_range("excitation " + std::to_string(index) + " is not a harmonic");
    Harmonic stepped = h->harmonic();
    stepped.frequency_Hz = frequency_Hz;
    loads[static_cast<std::size_t>(index)] = std::make_shared<HarmonicLoad>(stepped, h->node());
    return loads;
}

}  // namespace hxtube
