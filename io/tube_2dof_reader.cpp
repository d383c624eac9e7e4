// `tube.model = "2dof"` (the default): the paper's 2-DOF tube, eq. (19).
#include "hxtube/tubes/tube_2dof_model.hpp"
#include "tube_model_reader.hpp"

namespace hxtube {

namespace {

std::shared_ptr<const TubeModel> read_2dof(ConfigNode& n) {
    Tube2DofModel m;
    Tube2DofParams& t = m.params;
    t.mass_kg = n.number("mass_kg", "kg", t.mass_kg, positive());
    t.stiffness_N_per_m = n.number("stiffness_N_per_m", "N/m", t.stiffness_N_per_m, non_negative());
    t.damping_N_s_per_m = n.number("damping_N_s_per_m", "N s/m", t.damping_N_s_per_m, non_negative());
    return std::make_shared<Tube2DofModel>(std::move(m));
}

}  // namespace

HXTUBE_REGISTER_TUBE_MODEL(.name = "2dof", .order = 0, .read = read_2dof);

}  // namespace hxtube
