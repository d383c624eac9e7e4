// Run-spec shorthands for the tests: the 2-DOF tube's parameters and lists of loads.
#pragma once

#include <initializer_list>

#include "hxtube/loads/harmonic_load.hpp"
#include "hxtube/loads/random_load.hpp"
#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube::test {

// The run's 2-DOF tube parameters, to edit (the spec's own copy) or to read.
inline Tube2DofParams& tube_2dof(RunSpec& s) { return s.tube.edit<Tube2DofModel>().params; }
inline const Tube2DofParams& tube_2dof(const RunSpec& s) { return s.tube.as<Tube2DofModel>()->params; }

// Harmonic loads at a lumped tube's node.
inline Loads harmonics(std::initializer_list<Harmonic> hs) {
    Loads out;
    for (const Harmonic& h : hs) out.push_back(std::make_shared<HarmonicLoad>(h));
    return out;
}

// Load i's harmonic, to edit: the list's own copy of it.
inline Harmonic& harmonic_to_edit(Loads& loads, std::size_t i) {
    auto h = std::make_shared<HarmonicLoad>(*dynamic_cast<const HarmonicLoad*>(loads.at(i).get()));
    loads[i] = h;
    return h->harmonic();
}

// The random loads' force specs, in order.
inline std::vector<RandomForceSpec> random_force_specs(const RunSpec& s) {
    std::vector<RandomForceSpec> out;
    for (const RandomLoad* r : random_loads(s.loads)) out.push_back(r->force);
    return out;
}

}  // namespace hxtube::test
