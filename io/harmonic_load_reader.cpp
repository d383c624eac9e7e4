// An excitation of `type` "harmonic" (the default): a force at the lumped tube's node, or at a
// `node` of a tube with many.
#include <fmt/format.h>

#include "hxtube/loads/harmonic_load.hpp"
#include "load_reader.hpp"

namespace hxtube {

namespace {

Loads read_harmonic(ConfigNode& n, const RunSpec& spec) {
    const LoadNodes where = spec.tube->load_nodes();
    Harmonic h;
    int node = 0;
    if (where.nodes > 1) {
        node = static_cast<int>(n.integer("node", -1, 0, where.nodes - 1));
        if (node < 0) n.fail("node", fmt::format("the node the force acts on, 0..{}", where.nodes - 1));
    } else if (n.has("node")) {
        n.fail("node", fmt::format("no \"node\": the {} tube has one (set tube.model = \"fe\")", spec.tube->name()));
    }
    h.direction = n.choice("direction", "z", {"y", "z"}) == "y" ? 0 : 1;
    h.amplitude_N = n.number("amplitude_N", "N", 0.0, any_number());
    h.frequency_Hz = n.number("frequency_Hz", "Hz", 0.0, non_negative());
    h.phase_rad = n.number("phase_rad", "rad", 0.0, any_number());
    h.waveform = n.choice("waveform", "sine", {"sine", "cosine"}) == "sine" ? Harmonic::Waveform::sine
                                                                          : Harmonic::Waveform::cosine;
    h.start_s = n.number("start_s", "s", 0.0, non_negative());
    // Absent means "for the whole run"; JSON has no infinity.
    if (n.has("duration_s")) h.duration_s = n.number("duration_s", "s", 0.0, non_negative());
    else n.raw("duration_s");
    n.declare_unit("duration_s", "s");
    n.finish();
    return {std::make_shared<HarmonicLoad>(h, node)};
}

}  // namespace

HXTUBE_REGISTER_LOAD(.name = "harmonic", .order = 0, .read = read_harmonic);

}  // namespace hxtube
