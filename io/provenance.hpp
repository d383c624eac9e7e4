// Where an output came from: hxtube's version and git commit, the command line, the UTC time,
// the host and the libraries' versions. Written into every output file.
#pragma once

#include <nlohmann/json.hpp>

namespace hxtube {

// Called once by main with the process' arguments.
void record_command_line(int argc, char** argv);

nlohmann::json provenance();

// "hxtube VERSION (commit C)".
std::string version_text();

}  // namespace hxtube
