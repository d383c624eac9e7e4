// A loose support's config block (`support`, and each item of the fe tube's `supports`).
#pragma once

#include "config_reader.hpp"
#include "hxtube/core/parameters.hpp"

namespace hxtube {

void read_support(ConfigNode n, SupportParams& s);

}  // namespace hxtube
