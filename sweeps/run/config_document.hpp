// A config as the commands read it (run, validate, sweep, modes, and the Python bindings): a
// run or a sweep config, a sweep's base_config file read into an inline "base", each --merge
// fragment merged into the run config (a sweep's base), then each --set applied to the whole
// document. One place, so that --set /base/... and --merge work on every sweep as on a run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hxtube {

// A document with any of a sweep config's own keys (base, base_config, axes, tubes, analyses).
bool is_sweep_config(const nlohmann::json& doc);

// A sweep config with its base inline: "base_config" (a file name resolved against `base_dir`)
// read into "base". Throws ConfigError at /base_config for a file that cannot be read, or when
// both are given.
nlohmann::json with_inline_base(nlohmann::json doc, const std::string& base_dir);

// The document with the merges and overrides applied (a sweep's base inline first).
nlohmann::json prepared_config(nlohmann::json doc, const std::string& base_dir, const std::vector<std::string>& merges,
                               const std::vector<std::string>& sets);

// The folder a config file's relative names resolve against ("." for a bare name).
std::string config_dir(const std::string& file);

// The run config a run or a sweep document describes (a sweep's base), with ConfigErrors in a
// sweep's base naming /base: for the commands about one tube (modes).
nlohmann::json run_config_of(const nlohmann::json& doc, const std::string& base_dir);

}  // namespace hxtube
