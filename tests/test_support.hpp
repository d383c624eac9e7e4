// Shared fixtures for the tests: the paper's parameters and a few run helpers.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "config_reader.hpp"
#include "hxtube/single_run.hpp"
#include "run_config.hpp"

namespace hxtube::test {

inline std::string source_path(const std::string& rel) { return std::string(HXTUBE_SOURCE_DIR) + "/" + rel; }

// A file in a test's own scratch directory under the system's temporary directory.
inline std::filesystem::path scratch_in(const std::string& dir, const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / dir;
    std::filesystem::create_directories(d);
    return d / name;
}

// A shell command's exit code; Open MPI may run as root here (CI is root).
inline int sh(const std::string& cmd) {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    return WEXITSTATUS(std::system(cmd.c_str()));
}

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
