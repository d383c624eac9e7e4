// What each key of a run or sweep config means, by JSON pointer pattern ('*' for any index of
// an array of objects or any name where names vary): the one place a key's meaning is written. The parsers
// declare each key's type, unit, range and default (config_declarations.hpp); the JSON Schema
// (`hxtube schema --config run|sweep`) joins the two, and docs/reference/config_*.md are made
// from that. A test checks the table against the declarations both ways: no declared key without a
// meaning, no meaning without a declared key.
#pragma once

#include <string>
#include <vector>

namespace hxtube {

struct KeyMeaning {
    const char* pattern;  // e.g. "/excitation/*/amplitude_N"
    const char* meaning;
};

const std::vector<KeyMeaning>& run_key_meanings();
// The sweep config's own keys (its base is a run config).
const std::vector<KeyMeaning>& sweep_key_meanings();

// Whether `path` is one of `pattern`'s ('*' matching one path segment).
bool key_pattern_matches(const std::string& pattern, const std::string& path);

// The meaning of a declared key's path (array indices written '*'), "" when the table has none.
// A support of the `supports` list, a zone of tube.section_zones and of flow.zones take the
// meaning of the same key of `support`, tube.section and `flow`.
std::string run_key_meaning(const std::string& path);
std::string sweep_key_meaning(const std::string& path);

}  // namespace hxtube
