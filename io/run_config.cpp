#include "run_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <fmt/format.h>

#include "hxtube/core/numerics.hpp"
#include "hxtube/loads/random_load.hpp"
#include "hxtube/physics/support_geometry.hpp"
#include "flow_reader.hpp"
#include "load_reader.hpp"
#include "spectrum_reader.hpp"
#include "support_reader.hpp"
#include "tube_model_reader.hpp"
#include "tube_section_reader.hpp"

namespace hxtube {

namespace {

// About 12 steps per contact period (w dt = 0.5). Case 1 at K = 16e6 N/m uses w dt = 0.008.
constexpr double kMaxContactPhasePerStep = 0.5;

const TubeModelReader& read_tube(ConfigNode n, RunSpec& spec) {
    const std::vector<std::string> names = tube_model_names();
    const TubeModelReader& reader = *find_tube_model(n.choice("model", names.front(), names));
    spec.tube = TubeSpec(reader.read(n));
    n.finish();
    return reader;
}

void read_fluid(ConfigNode n, FluidParams& f) {
    f.density_kg_per_m3 = n.number("density_kg_per_m3", "kg/m^3", f.density_kg_per_m3, closed(0.0, kMaxDensity_kg_per_m3));
    f.viscosity_Pa_s = n.number("viscosity_Pa_s", "Pa s", f.viscosity_Pa_s, non_negative());
    n.finish();
}

void read_film(ConfigNode n, FilmParams& f) {
    f.model = n.choice("model", "short", {"short", "short_modified"}) == "short"
                  ? FilmModel::short_length
                  : FilmModel::short_length_modified;
    f.inertia = n.boolean("inertia", f.inertia);
    f.convective_inertia = n.choice("convective_inertia", "paper", {"paper", "lagrangian"}) == "paper"
                               ? ConvectiveInertia::paper
                               : ConvectiveInertia::lagrangian;
    ConfigNode fm = n.object("fmod");
    f.fmod.b = fm.number("b", "1", f.fmod.b, any_number());
    f.fmod.c = fm.number("c", "1", f.fmod.c, any_number());
    fm.finish();
    n.finish();
}

void read_excitation(std::vector<ConfigNode> items, RunSpec& spec) {
    const std::vector<std::string> types = load_type_names();
    for (ConfigNode& n : items) {
        const Loads loads = find_load_type(n.choice("type", types.front(), types))->read(n, spec);
        spec.loads.insert(spec.loads.end(), loads.begin(), loads.end());
    }
}

}  // namespace

RunConfig parse_run_config(const nlohmann::json& doc) {
    // A sweep config given where a run config is expected: say so, not "unknown key".
    if (doc.is_object())
        for (const char* key : kSweepConfigKeys)
            if (doc.contains(key))
                throw ConfigError::at(std::string("/") + key,
                                      "a run config has no \"" + std::string(key) +
                                          "\": this looks like a sweep config, which `hxtube sweep` runs");
    RunConfig out;
    RunSpec& s = out.spec;
    ConfigNode root(&doc, out.resolved, "");
    root.text("description", "");
    const TubeModelReader& tube = read_tube(root.object("tube"), s);
    read_support(root.object("support"), s.support);
    read_fluid(root.object("fluid"), s.fluid);
    read_film(root.object("film"), s.film);
    root.raw("supports");
    if (tube.read_supports) s.tube = TubeSpec(tube.read_supports(*s.tube, doc, out.resolved, s, root.units()));
    else if (root.has("supports"))
        root.fail("supports", fmt::format("no \"supports\" list: the {} tube has one \"support\"", tube.name));

    ConfigNode init = root.object("initial");
    // Read before assigning: a bad key throws, and a throw inside Eigen's comma initializer
    // trips its "too few coefficients" assertion while unwinding (found by the fuzzer).
    const double y0 = init.number("y_m", "m", 0.0, any_number()), z0 = init.number("z_m", "m", 0.0, any_number());
    const double vy0 = init.number("vy_m_per_s", "m/s", 0.0, any_number());
    const double vz0 = init.number("vz_m_per_s", "m/s", 0.0, any_number());
    s.initial << y0, z0, vy0, vz0;
    s.integration.initial_wall = init.choice("wall", "undeformed", {"undeformed", "quasi_static"}) == "quasi_static"
                                     ? InitialWall::quasi_static : InitialWall::undeformed;
    const WallGap start = wall_gap(s.support.geometry, bar_normal(s.support), s.initial.head<2>());
    if (start.e >= s.support.clearance_m)  // named at the coordinate that reaches furthest toward the wall
        init.fail(std::abs(start.n[1] * s.initial[1]) > std::abs(start.n[0] * s.initial[0]) ? "z_m" : "y_m",
                  fmt::format("an initial position inside the clearance (distance toward the wall {:g} m < {:g} m)",
                              start.e, s.support.clearance_m));
    init.finish();

    read_excitation(root.objects("excitation"), s);
    read_flow(root.object("flow"), s);
    if (tube.starts_at_rest && s.initial.squaredNorm() > 0)
        init.fail("y_m", fmt::format("an {} tube starting at rest (all initial values 0)", tube.name));

    ConfigNode integ = root.object("integration");
    std::vector<std::string> names;
    for (const SchemeTraits& t : schemes()) names.emplace_back(t.name);
    s.integration.scheme = find_scheme(integ.choice("scheme", traits(s.integration.scheme).name, names))->scheme;
    const bool adaptive = traits(s.integration.scheme).adaptive;
    s.integration.duration_s = integ.number("duration_s", "s", s.integration.duration_s, positive());
    s.integration.dt_s = integ.number("dt_s", "s", traits(s.integration.scheme).default_dt_s,
                                      {0.0, s.integration.duration_s, true, false});
    // The adaptive scheme's keys exist only for it, so that the resolved config runs again as is.
    if (adaptive) {
        s.integration.rtol = integ.number("rtol", "1", s.integration.rtol, closed(numerics::kMinRtol, 1e-1));
        s.integration.event_time_tol_s = integ.number("event_time_tol_s", "s", s.integration.event_time_tol_s,
                                                      closed(1e-15, s.integration.dt_s));
    } else {
        for (const char* key : {"rtol", "event_time_tol_s"})
            if (integ.has(key)) integ.fail(key, fmt::format("no \"{}\": it is for an adaptive scheme", key));
    }
    if (!random_loads_realisable(s.loads, s.integration.duration_s))
        integ.fail("duration_s", fmt::format("a random force realised over the run in at most {} samples "
                                             "({} per cycle of its highest frequency)",
                                             numerics::kMaxRandomSamples, numerics::kRandomSamplesPerCycle));
    integ.finish();
    // Fixed-step RK4 is unstable beyond w dt = 2.8; contact must be resolved well inside that.
    // The 2-DOF tube on its contact spring is the stiffest oscillator the step must follow. The
    // adaptive scheme's controller finds its own steps (dt_s is only its largest).
    if (const double w = s.tube->contact_rate_rad_per_s(s); w > 0 && !adaptive) {
        if (w * s.integration.dt_s > kMaxContactPhasePerStep)
            integ.fail("dt_s", fmt::format("a step resolving the contact oscillation: sqrt((k + K)/m) dt <= {} "
                                           "(dt <= {:.3g} s here)", kMaxContactPhasePerStep, kMaxContactPhasePerStep / w));
    }

    ConfigNode metrics = root.object("metrics");
    s.metrics_window_start_s = metrics.number("window_start_s", "s", 0.0, closed(0.0, s.integration.duration_s));
    s.reversal_min_eccentricity = metrics.number("reversal_min_eccentricity", "1", s.reversal_min_eccentricity, closed(0.0, 1.0));
    metrics.finish();

    ConfigNode output = root.object("output");
    s.keep_history = output.boolean("history", true);
    s.history_every = output.integer("history_every", 10, 1, 1'000'000'000);
    s.spectrum = read_spectrum(output, s.integration.duration_s - s.metrics_window_start_s, "the metrics window");
    s.impact_force_bins = static_cast<int>(output.integer("impact_force_bins", s.impact_force_bins, 1, 100000));
    if (const nlohmann::json* nodes = output.raw("node_histories")) {
        if (!tube.read_node_histories)
            output.fail("node_histories", fmt::format("no \"node_histories\": the {} tube has no nodes to record", tube.name));
        s.tube = TubeSpec(tube.read_node_histories(*s.tube, output, *nodes));
    }
    output.finish();
    root.finish();
    out.units = *root.units();
    return out;
}

}  // namespace hxtube
