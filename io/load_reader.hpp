// How a config names and reads a load: an `excitation` item's `type` chooses one of the
// registered readers. A load type is its engine class (hxtube/loads/load.hpp) and a reader that
// registers itself (HXTUBE_REGISTER_LOAD).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "config_reader.hpp"
#include "hxtube/tubes/run_spec.hpp"
#include "registry.hpp"

namespace hxtube {

struct LoadReader {
    std::string name;  // its excitation `type`
    int order = 0;     // its place among the choices (the first is the default)
    // The loads of one excitation item (a random force in "yz" is two), on the run read so far
    // (its tube, support and fluid, and the loads before it).
    std::function<Loads(ConfigNode& item, const RunSpec& spec)> read = nullptr;
};

const LoadReader* find_load_type(const std::string& name);
std::vector<std::string> load_type_names();

#define HXTUBE_REGISTER_LOAD(...) HXTUBE_REGISTER_ENTRY(::hxtube::LoadReader, "load", __VA_ARGS__)

}  // namespace hxtube
