// Config pieces the tube models share: a tube's cross-section, DOF names, density bounds.
#pragma once

#include <string>

#include "config_reader.hpp"
#include "hxtube/physics/beam_fe.hpp"

namespace hxtube {

// Densities above any material's (osmium: 22,600 kg/m^3) are typos; far above, they make the
// mass matrix infinite and fail in the eigensolver instead of at the key.
inline constexpr double kMaxDensity_kg_per_m3 = 1e5;

void read_section(ConfigNode sec, TubeSection& s);
// The index of a DOF name among "x", "y", "z", "rx", "ry", "rz" (fails at `key` otherwise).
int dof_index(ConfigNode& n, const std::string& key, const std::string& name);

}  // namespace hxtube
