// What a tube model records of a run beyond its supports' metrics and histories.
#pragma once

#include <optional>
#include <vector>

#include "hxtube/physics/beam_fe.hpp"
#include "hxtube/tubes/node_history.hpp"

namespace hxtube {

struct ModelOutputs {
    std::optional<Modes> modes;               // of a finite-element tube, as the run used them
    std::vector<NodeHistory> node_histories;  // the nodes FeTubeSpec::history_nodes asks for
};

}  // namespace hxtube
