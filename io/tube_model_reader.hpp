// How a config names and reads a tube model: `tube.model` chooses one of the registered
// readers. A tube model is one file that defines it and registers its reader
// (HXTUBE_REGISTER_TUBE_MODEL); the config reader, the schema and the sweeps find it there.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_reader.hpp"
#include "hxtube/tubes/run_spec.hpp"
#include "registry.hpp"

namespace hxtube {

struct TubeModelReader {
    std::string name;  // its `tube.model`
    int order = 0;     // its place among the choices (the first is the default)
    // The model from its `tube` block (every key but "model").
    std::function<std::shared_ptr<const TubeModel>(ConfigNode& tube)> read = nullptr;
    // A model with its own list of loose supports (the fe tube's `supports`), read once
    // `support`, `fluid` and `film` are; returns the model with them. Null: the model's one
    // support is `support`, and a `supports` list is an error.
    std::function<std::shared_ptr<const TubeModel>(const TubeModel& model, const nlohmann::json& doc,
                                                   nlohmann::json& resolved, const RunSpec& spec,
                                                   const std::shared_ptr<UnitMap>& units)>
        read_supports = nullptr;
    // The nodes whose displacements a run records (`output.node_histories`, already read as
    // JSON); returns the model with them. Null: the model has no nodes to record.
    std::function<std::shared_ptr<const TubeModel>(const TubeModel& model, ConfigNode& output, const nlohmann::json& nodes)>
        read_node_histories = nullptr;
    bool starts_at_rest = false;  // whether the `initial` state must be zero
};

// The registered reader of `tube.model` = name, or null.
const TubeModelReader* find_tube_model(const std::string& name);
std::vector<std::string> tube_model_names();

#define HXTUBE_REGISTER_TUBE_MODEL(...) HXTUBE_REGISTER_ENTRY(::hxtube::TubeModelReader, "tube model", __VA_ARGS__)

}  // namespace hxtube
