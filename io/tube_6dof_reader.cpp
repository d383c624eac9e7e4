// `tube.model = "6dof"`: the paper's 6-DOF tube, eq. (21) (docs/CONTACT.md): every DOF from a
// simply supported span, then any DOF's own values; rotations take rotational units.
#include "hxtube/tubes/tube_6dof_model.hpp"
#include "tube_model_reader.hpp"
#include "tube_section_reader.hpp"

namespace hxtube {

namespace {

std::shared_ptr<const TubeModel> read_6dof(ConfigNode& n) {
    Tube6DofModel m;
    Tube6DofParams& p = m.params;
    TubeSection section;
    read_section(n.object("section"), section);
    const double span = n.number("span_m", "m", 0.6, positive());
    p = simply_supported_midspan(section, span, n.number("damping_ratio", "1", 0.0, closed(0.0, 1.0)));
    ConfigNode dofs = n.object("dofs");
    static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (std::size_t i = 0; i < 6; ++i) {
        if (!dofs.has(names[i])) continue;
        ConfigNode d = dofs.object(names[i]);
        const bool rot = i >= 3;
        p.mass[i] = d.number(rot ? "inertia_kg_m2" : "mass_kg", rot ? "kg m^2" : "kg", p.mass[i], positive());
        p.stiffness[i] = d.number(rot ? "stiffness_N_m_per_rad" : "stiffness_N_per_m", rot ? "N m/rad" : "N/m", p.stiffness[i], non_negative());
        p.damping[i] = d.number(rot ? "damping_N_m_s_per_rad" : "damping_N_s_per_m", rot ? "N m s/rad" : "N s/m", p.damping[i], non_negative());
        p.held[i] = d.boolean("held", false);
        if (p.held[i] && (i == 1 || i == 2)) d.fail("held", "false: y and z carry the support");
        d.finish();
    }
    dofs.finish();
    return std::make_shared<Tube6DofModel>(std::move(m));
}

}  // namespace

HXTUBE_REGISTER_TUBE_MODEL(.name = "6dof", .order = 1, .read = read_6dof);

}  // namespace hxtube
