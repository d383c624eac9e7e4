#include "load_reader.hpp"

namespace hxtube {

const LoadReader* find_load_type(const std::string& name) { return Registry<LoadReader>::instance().find(name); }

std::vector<std::string> load_type_names() { return Registry<LoadReader>::instance().names(); }

}  // namespace hxtube
