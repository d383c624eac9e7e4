#include "hxtube/tubes/tube_model.hpp"

#include "hxtube/tubes/run_spec.hpp"
#include "hxtube/tubes/tube_2dof_model.hpp"

namespace hxtube {

TubeSpec::TubeSpec() : m_(std::make_shared<Tube2DofModel>()) {}

std::vector<SupportSite> LumpedTubeModel::supports(const RunSpec& spec) const { return {{-1, spec.support}}; }

double LumpedTubeModel::outer_diameter_m(const RunSpec& spec) const { return 2 * spec.support.tube_radius(); }

}  // namespace hxtube
