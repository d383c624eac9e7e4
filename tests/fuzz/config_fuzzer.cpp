// libFuzzer target: any byte string through the JSON and run-config parsers must either parse
// or raise ConfigError; anything else (a crash, another exception, a sanitizer report) is a bug.
// Build and run: docs/RELIABILITY.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config_reader.hpp"
#include "run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        hxtube::parse_run_config(hxtube::parse_json_text(text, "fuzz input"));
    } catch (const hxtube::ConfigError&) {
    }
    return 0;
}
