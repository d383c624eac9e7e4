// Shared fixtures for the tests: the paper's parameters and a few run helpers.
#pragma once

#include <string>

#include "config_reader.hpp"
#include "hxtube/single_run.hpp"
#include "run_config.hpp"

namespace hxtube::test {

inline std::string source_path(const std::string& rel) { return std::string(HXTUBE_SOURCE_DIR) + "/" + rel; }

// The paper's Section 5 support and fluid, as FilmGeometry.
inline FilmGeometry paper_geometry(double LD = 0.5) {
    SupportParams s;
    s.length_over_diameter = LD;
    return {s.R(), s.clearance_m, s.L()};
}

// Case 1 of the paper (free decaying orbit) at a given step and scheme.
inline RunSpec case1(double dt = 1e-6, Scheme scheme = Scheme::rk4_added_mass) {
    RunSpec r = parse_run_config(read_json_file(source_path("configs/case1.json"))).spec;
    r.integration.dt_s = dt;
    r.integration.scheme = scheme;
    r.keep_history = false;
    return r;
}


}  // namespace hxtube::test
