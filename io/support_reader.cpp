#include "support_reader.hpp"

#include <fmt/format.h>

#include "hxtube/physics/support_geometry.hpp"

namespace hxtube {

namespace {

void read_friction(ConfigNode n, FrictionParams& f) {
    f.mu0 = n.number("mu0", "1", f.mu0, non_negative());
    f.full_angle_deg = n.number("full_angle_deg", "deg", f.full_angle_deg, {0.0, 90.0, true, false});
    f.static_over_kinetic = n.number("static_over_kinetic", "1", f.static_over_kinetic, non_negative());
    f.stick_velocity_m_per_s = n.number("stick_velocity_m_per_s", "m/s", f.stick_velocity_m_per_s, positive());
    n.finish();
}

}  // namespace

void read_support(ConfigNode n, SupportParams& s) {
    std::vector<std::string> names;
    for (const SupportType& t : support_types()) names.emplace_back(t.name);
    const SupportType& type = *find_support_type(n.choice("type", support_types().front().name, names));
    s.geometry = type.geometry;
    s.wet = type.wet;
    if (type.has_bar_normal)
        s.bar_normal_deg = n.number("bar_normal_deg", "deg", s.bar_normal_deg, any_number());
    else if (n.has("bar_normal_deg"))
        n.fail("bar_normal_deg", fmt::format("no \"bar_normal_deg\": \"type\": \"{}\" has no bars", type.name));
    s.hole_diameter_m = n.number("hole_diameter_m", "m", s.hole_diameter_m, positive());
    s.clearance_m = n.number("clearance_m", "m", s.clearance_m, positive());
    if (s.clearance_m >= s.R()) n.fail("clearance_m", fmt::format("a clearance below the hole radius {:g} m", s.R()));
    s.length_over_diameter = n.number("length_over_diameter", "1", s.length_over_diameter, positive());
    s.inclination_deg = n.number("inclination_deg", "deg", s.inclination_deg, {0.0, 90.0, false, true});
    s.roughness_m = n.number("roughness_m", "m", s.roughness_m, positive());
    if (s.hs() + s.hr() >= s.clearance_m)
        n.fail("roughness_m", fmt::format("hr + hs = {:g} m + {:g} m below the clearance {:g} m",
                                          s.hr(), s.hs(), s.clearance_m));
    s.K_N_per_m = n.number("K_N_per_m", "N/m", s.K_N_per_m, positive());
    s.beta_s_per_m = n.number("beta_s_per_m", "s/m", s.beta_s_per_m, non_negative());
    s.operating_pressure_Pa = n.number("operating_pressure_Pa", "Pa", s.operating_pressure_Pa, non_negative());
    s.vapour_pressure_Pa = n.number("vapour_pressure_Pa", "Pa", s.vapour_pressure_Pa, closed(0.0, s.operating_pressure_Pa));
    s.contact_tangential_film =
        n.choice("contact_tangential_film", "continuous", {"continuous", "paper_frozen"}) == "continuous"
            ? ContactTangentialFilm::continuous
            : ContactTangentialFilm::paper_frozen;
    s.contact_zone_gap = n.choice("contact_zone_gap", "film", {"film", "geometric"}) == "film"
                             ? ContactZoneGap::film
                             : ContactZoneGap::geometric;
    s.contact_exit = n.choice("contact_exit", "film_balance", {"film_balance", "unloaded"}) == "film_balance"
                         ? ContactExit::film_balance
                         : ContactExit::unloaded;
    read_friction(n.object("friction"), s.friction);
    n.finish();
}

}  // namespace hxtube
