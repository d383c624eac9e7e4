#include "spectrum_reader.hpp"

#include <fmt/format.h>

namespace hxtube {

std::optional<SpectrumOptions> read_spectrum(ConfigNode& parent, double span_s, const std::string& span) {
    ConfigNode s = parent.object("spectrum");
    if (s.empty()) return std::nullopt;
    SpectrumOptions o;
    o.segment_s = s.number("segment_s", "s", o.segment_s, positive());
    o.sample_rate_Hz = s.number("sample_rate_Hz", "Hz", o.sample_rate_Hz, {0.0, 1e7, true, false});
    if (o.segment_s * o.sample_rate_Hz > 1e7) s.fail("segment_s", "a segment of at most 1e7 samples");
    if (o.segment_s > span_s) s.fail("segment_s", fmt::format("a segment within the {:g} s of {}", span_s, span));
    s.finish();
    return o;
}

}  // namespace hxtube
