#include "run_config.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hxtube {

namespace {

void read_tube(ConfigNode n, Tube2DofParams& t) {
    n.choice("model", "2dof", {"2dof"});
    t.mass_kg = n.number("mass_kg", t.mass_kg, positive());
    t.stiffness_N_per_m = n.number("stiffness_N_per_m", t.stiffness_N_per_m, non_negative());
    t.damping_N_s_per_m = n.number("damping_N_s_per_m", t.damping_N_s_per_m, non_negative());
    n.finish();
}

void read_friction(ConfigNode n, FrictionParams& f) {
    f.mu0 = n.number("mu0", f.mu0, non_negative());
    f.full_angle_deg = n.number("full_angle_deg", f.full_angle_deg, {0.0, 90.0, true, false});
    f.static_over_kinetic = n.number("static_over_kinetic", f.static_over_kinetic, non_negative());
    f.stick_velocity_m_per_s = n.number("stick_velocity_m_per_s", f.stick_velocity_m_per_s, positive());
    n.finish();
}

void read_support(ConfigNode n, SupportParams& s) {
    s.hole_diameter_m = n.number("hole_diameter_m", s.hole_diameter_m, positive());
    s.clearance_m = n.number("clearance_m", s.clearance_m, positive());
    if (s.clearance_m >= s.R()) n.fail("clearance_m", fmt::format("a clearance below the hole radius {:g} m", s.R()));
    s.length_over_diameter = n.number("length_over_diameter", s.length_over_diameter, positive());
    s.inclination_deg = n.number("inclination_deg", s.inclination_deg, {0.0, 90.0, false, true});
    s.roughness_m = n.number("roughness_m", s.roughness_m, positive());
    if (s.hs() + s.hr() >= s.clearance_m)
        n.fail("roughness_m", fmt::format("hr + hs = {:g} m + {:g} m below the clearance {:g} m",
                                          s.hr(), s.hs(), s.clearance_m));
    s.K_N_per_m = n.number("K_N_per_m", s.K_N_per_m, positive());
    s.beta_s_per_m = n.number("beta_s_per_m", s.beta_s_per_m, non_negative());
    s.operating_pressure_Pa = n.number("operating_pressure_Pa", s.operating_pressure_Pa, non_negative());
    s.vapour_pressure_Pa = n.number("vapour_pressure_Pa", s.vapour_pressure_Pa, closed(0.0, s.operating_pressure_Pa));
    s.contact_tangential_film =
        n.choice("contact_tangential_film", "continuous", {"continuous", "paper_frozen"}) == "continuous"
            ? ContactTangentialFilm::continuous
            : ContactTangentialFilm::paper_frozen;
    s.contact_zone_gap = n.choice("contact_zone_gap", "film", {"film", "geometric"}) == "film"
                             ? ContactZoneGap::film
                             : ContactZoneGap::geometric;
    read_friction(n.object("friction"), s.friction);
    n.finish();
}

void read_fluid(ConfigNode n, FluidParams& f) {
    f.density_kg_per_m3 = n.number("density_kg_per_m3", f.density_kg_per_m3, non_negative());
    f.viscosity_Pa_s = n.number("viscosity_Pa_s", f.viscosity_Pa_s, non_negative());
    n.finish();
}

void read_film(ConfigNode n, FilmParams& f) {
    f.model = n.choice("model", "short", {"short", "short_modified"}) == "short"
                  ? FilmModel::short_length
                  : FilmModel::short_length_modified;
    f.inertia = n.boolean("inertia", f.inertia);
    ConfigNode fm = n.object("fmod");
    f.fmod.b = fm.number("b", f.fmod.b, any_number());
    f.fmod.c = fm.number("c", f.fmod.c, any_number());
    fm.finish();
    n.finish();
}

void read_excitation(std::vector<ConfigNode> items, Excitation& x) {
    for (ConfigNode& n : items) {
        Harmonic h;
        h.direction = n.choice("direction", "z", {"y", "z"}) == "y" ? 0 : 1;
        h.amplitude_N = n.number("amplitude_N", 0.0, any_number());
        h.frequency_Hz = n.number("frequency_Hz", 0.0, non_negative());
        h.phase_rad = n.number("phase_rad", 0.0, any_number());
        h.waveform = n.choice("waveform", "sine", {"sine", "cosine"}) == "sine" ? Harmonic::Waveform::sine
                                                                              : Harmonic::Waveform::cosine;
        h.start_s = n.number("start_s", 0.0, non_negative());
        // Absent means "for the whole run"; JSON has no infinity.
        if (n.has("duration_s")) h.duration_s = n.number("duration_s", 0.0, non_negative());
        else n.raw("duration_s");
        n.finish();
        x.harmonics.push_back(h);
    }
}

}  // namespace

RunConfig parse_run_config(const nlohmann::json& doc) {
    RunConfig out;
    RunSpec& s = out.spec;
    ConfigNode root(&doc, out.resolved, "");
    read_tube(root.object("tube"), s.tube);
    read_support(root.object("support"), s.support);
    read_fluid(root.object("fluid"), s.fluid);
    read_film(root.object("film"), s.film);

    ConfigNode init = root.object("initial");
    s.initial << init.number("y_m", 0.0, any_number()), init.number("z_m", 0.0, any_number()),
        init.number("vy_m_per_s", 0.0, any_number()), init.number("vz_m_per_s", 0.0, any_number());
    if (s.initial.head<2>().norm() >= s.support.clearance_m)
        init.fail("y_m", fmt::format("an initial position inside the clearance (|(y, z)| < {:g} m)",
                                     s.support.clearance_m));
    init.finish();

    read_excitation(root.objects("excitation"), s.excitation);

    ConfigNode integ = root.object("integration");
    s.integration.scheme = integ.choice("scheme", "rk4_added_mass", {"rk4_added_mass", "rk4_lagged"}) ==
                                   "rk4_added_mass"
                               ? Scheme::rk4_added_mass
                               : Scheme::rk4_lagged;
    s.integration.duration_s = integ.number("duration_s", s.integration.duration_s, positive());
    s.integration.dt_s = integ.number("dt_s", s.integration.dt_s, {0.0, s.integration.duration_s, true, false});
    integ.finish();

    ConfigNode metrics = root.object("metrics");
    s.metrics_window_start_s = metrics.number("window_start_s", 0.0, closed(0.0, s.integration.duration_s));
    s.reversal_min_eccentricity = metrics.number("reversal_min_eccentricity", s.reversal_min_eccentricity, closed(0.0, 1.0));
    metrics.finish();

    ConfigNode output = root.object("output");
    s.keep_history = output.boolean("history", true);
    s.history_every = output.integer("history_every", 10, 1, 1'000'000'000);
    output.finish();
    root.finish();
    return out;
}

}  // namespace hxtube
