// Where an output came from: hxtube's version and git commit, the command line, the UTC time,
// the host and the libraries' versions. Written into every output file.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

namespace hxtube {

// Called once by main with the process' arguments.
void record_command_line(int argc, char** argv);

nlohmann::json provenance();

// The text fields of provenance() that every output file also carries as attributes of its
// own, so that a reader needs no JSON parser to tell where a file came from.
struct ProvenanceField {
    const char* key;
    const char* description;
};
const std::vector<ProvenanceField>& provenance_fields();

// "hxtube VERSION (commit C)".
std::string version_text();

}  // namespace hxtube
