#include "hxtube/tubes/run_spec.hpp"

namespace hxtube {

Support make_support(const RunSpec& spec) {
    const SchemeTraits& t = traits(spec.integration.scheme);
    return Support(spec.support, spec.fluid, spec.film, t.inertia, spec.skips, t.wall_rate);
}

}  // namespace hxtube
