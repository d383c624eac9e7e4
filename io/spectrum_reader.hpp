// The "spectrum" block (a run's output, a random response's options): the Welch PSD's segment
// and sample rate (hxtube/observers/response_spectrum.hpp).
#pragma once

#include <optional>
#include <string>

#include "config_reader.hpp"
#include "hxtube/observers/response_spectrum.hpp"

namespace hxtube {

// None when `parent` has no "spectrum"; a segment longer than `span_s` (what the spectrum is
// taken over, named `span`) is an error at its key.
std::optional<SpectrumOptions> read_spectrum(ConfigNode& parent, double span_s, const std::string& span);

}  // namespace hxtube
