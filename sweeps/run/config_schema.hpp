// JSON Schemas (draft 2020-12) of the run and the sweep config, made from what the parsers
// declare (config_declarations.hpp) while they read every shipped config and its variants
// (explore() in the .cpp): the parsers stay the one definition of the language. The schemas are checked in (results_schema/*.schema.json; `hxtube schema --config`),
// a test fails when they drift, and every shipped config validates against them.
//
// What a schema cannot say, the parser still checks: relations between keys (a start inside
// the clearance, a band inside the solver's range), required keys, files named by base_config.
// Keys whose value the parser interprets itself (a list of node numbers or "all", a sweep's
// `set` of JSON pointers) accept any JSON here. `null` means "the default", as in the parser.
#pragma once

#include <nlohmann/json.hpp>

namespace hxtube {

nlohmann::json run_config_schema();
nlohmann::json sweep_config_schema();

}  // namespace hxtube
