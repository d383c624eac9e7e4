#include "tube_section_reader.hpp"

#include "hxtube/physics/added_mass.hpp"

namespace hxtube {

namespace {
// A hydrodynamic mass coefficient is about 1 for an isolated tube and a few in a confined
// bundle; 100 bounds it as far above as the density bound does (a larger one makes the mass
// matrix infinite, an eigensolver failure instead of an error at the key).
constexpr double kMaxAddedMassCoefficient = 100;
}  // namespace

int dof_index(ConfigNode& n, const std::string& key, const std::string& name) {
    static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (int i = 0; i < 6; ++i)
        if (name == names[i]) return i;
    n.fail(key, "DOF names among \"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"");
}

void read_section(ConfigNode sec, TubeSection& s) {
    s.outer_diameter_m = sec.number("outer_diameter_m", "m", s.outer_diameter_m, positive());
    s.wall_thickness_m = sec.number("wall_thickness_m", "m", s.wall_thickness_m, {0.0, 0.5 * s.outer_diameter_m, true, false});
    s.E_Pa = sec.number("E_Pa", "Pa", s.E_Pa, positive());
    s.poisson = sec.number("poisson", "1", s.poisson, {-1.0, 0.5, true, true});
    s.density_kg_per_m3 = sec.number("density_kg_per_m3", "kg/m^3", s.density_kg_per_m3, {0.0, kMaxDensity_kg_per_m3, true, false});
    s.internal_fluid_density_kg_per_m3 = sec.number("internal_fluid_density_kg_per_m3", "kg/m^3", s.internal_fluid_density_kg_per_m3, closed(0.0, kMaxDensity_kg_per_m3));
    s.external_fluid_density_kg_per_m3 = sec.number("external_fluid_density_kg_per_m3", "kg/m^3", s.external_fluid_density_kg_per_m3, closed(0.0, kMaxDensity_kg_per_m3));
    // Either the user's coefficient or the confinement correlation's for an array and pitch.
    ConfigNode conf = sec.object("added_mass_confinement");
    if (!conf.empty()) {
        if (sec.has("added_mass_coefficient"))
            sec.fail("added_mass_coefficient", "no added_mass_coefficient with added_mass_confinement (it gives the coefficient)");
        const TubeArray array = conf.choice("array", "triangular", {"triangular", "square"}) == "triangular" ? TubeArray::triangular
                                                                                                         : TubeArray::square;
        s.added_mass_coefficient = confined_added_mass_coefficient(array, conf.required_number("pitch_ratio", "1", {1.0, 100.0, true, false}));
    } else {
        s.added_mass_coefficient = sec.number("added_mass_coefficient", "1", s.added_mass_coefficient, closed(0.0, kMaxAddedMassCoefficient));
    }
    conf.finish();
    sec.finish();
}

}  // namespace hxtube
