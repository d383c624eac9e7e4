#include "tube_model_reader.hpp"

namespace hxtube {

const TubeModelReader* find_tube_model(const std::string& name) { return Registry<TubeModelReader>::instance().find(name); }

std::vector<std::string> tube_model_names() { return Registry<TubeModelReader>::instance().names(); }

}  // namespace hxtube
