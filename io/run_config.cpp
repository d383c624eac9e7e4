#include "run_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <fmt/format.h>

#include "hxtube/cross_flow_spectrum.hpp"
#include "hxtube/numerics.hpp"
#include "hxtube/support_geometry.hpp"

namespace hxtube {

namespace {
// Densities above any material's (osmium: 22,600 kg/m^3) are typos; far above, they make the
// mass matrix infinite and fail in the eigensolver instead of at the key.
constexpr double kMaxDensity = 1e5;
// A hydrodynamic mass coefficient is about 1 for an isolated tube and a few in a confined
// bundle; 100 bounds it as far above as the density bound (a mutant with 1e308 made the mass
// matrix infinite, exit 1 from the eigensolver).
constexpr double kMaxAddedMassCoefficient = 100;
}  // namespace

namespace {

// About 12 steps per contact period (w dt = 0.5). Case 1 at K = 16e6 N/m uses w dt = 0.008.
constexpr double kMaxContactPhasePerStep = 0.5;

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
    s.density_kg_per_m3 = sec.number("density_kg_per_m3", "kg/m^3", s.density_kg_per_m3, {0.0, kMaxDensity, true, false});
    s.internal_fluid_density_kg_per_m3 = sec.number("internal_fluid_density_kg_per_m3", "kg/m^3", s.internal_fluid_density_kg_per_m3, closed(0.0, kMaxDensity));
    s.external_fluid_density_kg_per_m3 = sec.number("external_fluid_density_kg_per_m3", "kg/m^3", s.external_fluid_density_kg_per_m3, closed(0.0, kMaxDensity));
    s.added_mass_coefficient = sec.number("added_mass_coefficient", "1", s.added_mass_coefficient, closed(0.0, kMaxAddedMassCoefficient));
    sec.finish();
}

// The 6-DOF tube (docs/MODEL.md): every DOF from a simply supported span, then any DOF's own
// values; rotations take rotational units.
void read_tube_6dof(ConfigNode& n, Tube6DofParams& p) {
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
}

// The finite-element tube (docs/FE_TUBE.md); the loose supports and forces are read elsewhere.
void read_fe_tube(ConfigNode& n, FeTubeSpec& fe) {
    BeamModel& b = fe.beam;
    b.length_m = n.number("length_m", "m", b.length_m, positive());
    b.elements = static_cast<int>(n.integer("elements", b.elements, 1, 2000));
    b.shear_deformation = n.boolean("shear_deformation", true);
    b.rotary_inertia = n.boolean("rotary_inertia", true);
    fe.modes = static_cast<int>(n.integer("modes", fe.modes, 1, kMaxModes));
    fe.modal_damping = n.number("modal_damping", "1", fe.modal_damping, {0.0, 1.0, false, true});
    read_section(n.object("section"), b.section);
    for (ConfigNode& c : n.objects("constraints")) {
        std::vector<int> nodes;
        const nlohmann::json* nj = c.raw("nodes");
        if (nj && nj->is_string() && *nj == "all") {
            for (int i = 0; i < b.nodes(); ++i) nodes.push_back(i);
        } else if (nj && nj->is_array()) {
            for (const auto& v : *nj) {
                if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() >= b.nodes())
                    c.fail("nodes", fmt::format("\"all\" or node indices 0..{}", b.nodes() - 1));
                nodes.push_back(v.get<int>());
            }
        } else {
            c.fail("nodes", fmt::format("\"all\" or node indices 0..{}", b.nodes() - 1));
        }
        const nlohmann::json* dj = c.raw("dofs");
        if (!dj || !dj->is_array() || dj->empty()) c.fail("dofs", "a list of DOF names such as [\"y\", \"z\"]");
        const bool spring = c.has("stiffness");
        const double k = spring ? c.number("stiffness", "N/m or N m/rad", 0.0, non_negative()) : 0.0;
        if (!spring) c.raw("stiffness");
        for (const auto& d : *dj) {
            const int dof = dof_index(c, "dofs", d.is_string() ? d.get<std::string>() : "");
            for (int node : nodes) b.constraints.push_back({node, dof, !spring, k});
        }
        c.finish();
    }
}

void read_tube(ConfigNode n, RunSpec& spec) {
    Tube2DofParams& t = spec.tube;
    const std::string model = n.choice("model", "2dof", {"2dof", "6dof", "fe"});
    if (model == "fe") {
        spec.fe.emplace();
        read_fe_tube(n, *spec.fe);
    } else if (model == "6dof") {
        spec.tube6.emplace();
        read_tube_6dof(n, *spec.tube6);
    } else {
        t.mass_kg = n.number("mass_kg", "kg", t.mass_kg, positive());
        t.stiffness_N_per_m = n.number("stiffness_N_per_m", "N/m", t.stiffness_N_per_m, non_negative());
        t.damping_N_s_per_m = n.number("damping_N_s_per_m", "N s/m", t.damping_N_s_per_m, non_negative());
    }
    n.finish();
}

void read_friction(ConfigNode n, FrictionParams& f) {
    f.mu0 = n.number("mu0", "1", f.mu0, non_negative());
    f.full_angle_deg = n.number("full_angle_deg", "deg", f.full_angle_deg, {0.0, 90.0, true, false});
    f.static_over_kinetic = n.number("static_over_kinetic", "1", f.static_over_kinetic, non_negative());
    f.stick_velocity_m_per_s = n.number("stick_velocity_m_per_s", "m/s", f.stick_velocity_m_per_s, positive());
    n.finish();
}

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

void read_fluid(ConfigNode n, FluidParams& f) {
    f.density_kg_per_m3 = n.number("density_kg_per_m3", "kg/m^3", f.density_kg_per_m3, closed(0.0, kMaxDensity));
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

// A list of numbers at `key`, each checked against r.
std::vector<double> read_numbers(ConfigNode& n, const std::string& key, const char* unit, const Range& r,
                                 const std::string& expected) {
    const nlohmann::json* j = n.raw(key);
    if (!j || !j->is_array() || j->size() < 2) n.fail(key, expected);
    std::vector<double> v;
    for (const auto& x : *j) {
        if (!x.is_number() || !r.contains(x.get<double>())) n.fail(key, expected);
        v.push_back(x.get<double>());
    }
    n.declare_unit(key, unit);
    return v;
}

// The seed stream of an entry's shared part, far from the entries' own (one per force).
constexpr std::size_t kSharedStream = std::size_t{1} << 32;

// {"frequency_Hz": [...], "N2_per_Hz": [...], "scale"}: a one-sided PSD table, of force per
// unit length ("N2_per_m2_per_Hz") over a span.
ForcePsd read_psd_table(ConfigNode psd, bool span) {
    ForcePsd out;
    const char* density = span ? "N2_per_m2_per_Hz" : "N2_per_Hz";
    out.frequency_Hz = read_numbers(psd, "frequency_Hz", "Hz", positive(), "at least two positive frequencies, strictly increasing");
    if (!std::is_sorted(out.frequency_Hz.begin(), out.frequency_Hz.end(), std::less_equal<>()))
        psd.fail("frequency_Hz", "at least two positive frequencies, strictly increasing");
    out.N2_per_Hz = read_numbers(psd, density, span ? "N2/(m2 Hz)" : "N2/Hz", non_negative(),
                                 span ? "one non-negative one-sided PSD of force per length ((N/m)^2/Hz) per frequency"
                                      : "one non-negative one-sided force PSD (N^2/Hz) per frequency");
    if (out.N2_per_Hz.size() != out.frequency_Hz.size())
        psd.fail(density, fmt::format("{} densities, one per frequency", out.frequency_Hz.size()));
    // A flow level: the table's shape at another intensity, sweepable as one number.
    const double scale = psd.number("scale", "1", 1.0, non_negative());
    for (double& v : out.N2_per_Hz) v *= scale;
    const double variance = out.variance();
    if (!(variance > 0 && std::isfinite(variance)))
        psd.fail(scale == 0 ? "scale" : density, "densities whose integral is above zero and finite");
    psd.finish();
    return out;
}

// A named cross-flow spectrum in place of a table (docs/RANDOM.md "Named cross-flow spectra"):
// the line load's one-sided PSD over "band_Hz", the tube's diameter from the tube and the fluid
// from "fluid".
ForcePsd read_cross_flow(ConfigNode n, const RunSpec& spec) {
    const std::string model = n.choice("spectrum", "code_aster_long_cor_2",
                                       {"code_aster_long_cor_1", "code_aster_long_cor_2", "code_aster_long_cor_3"});
    CrossFlow flow;
    flow.gap_velocity_m_per_s = n.required_number("gap_velocity_m_per_s", "m/s", positive());
    flow.density_kg_per_m3 = spec.fluid.density_kg_per_m3;
    flow.tube_diameter_m = spec.fe ? spec.fe->beam.section.outer_diameter_m : 2 * spec.support.tube_radius();
    if (!(flow.density_kg_per_m3 > 0)) n.fail("spectrum", "a fluid with a density (/fluid/density_kg_per_m3 > 0) to buffet the tube");
    CrossFlowSpectrum& s = flow.spectrum;
    if (model == "code_aster_long_cor_1") {
        s = CrossFlowSpectrum::reynolds_model(flow.gap_velocity_m_per_s * flow.tube_diameter_m *
                                              flow.density_kg_per_m3 / spec.fluid.viscosity_Pa_s);
    } else {
        // Models 2 and 3 take their coefficients from the user as code_aster does, its values the defaults.
        const bool knee = model == "code_aster_long_cor_2";
        s = knee ? CrossFlowSpectrum::knee_model() : CrossFlowSpectrum::two_slopes_model();
        s.f_rc = n.number("reduced_frequency_knee", "1", s.f_rc, positive());
        s.phi0 = n.number("phi0", "1", s.phi0, positive());
        s.beta = n.number("beta", "1", s.beta, closed(knee ? 0.0 : -10.0, 10.0));
        if (!knee) {
            s.phi0_high = n.number("phi0_high", "1", s.phi0_high, positive());
            s.beta_high = n.number("beta_high", "1", s.beta_high, closed(-10.0, 10.0));
        }
    }
    const std::string expected = "[f_lo, f_hi], 0 < f_lo < f_hi: the band the force is synthesised over (Hz)";
    const std::vector<double> band = read_numbers(n, "band_Hz", "Hz", positive(), expected);
    if (band.size() != 2 || !(band[0] < band[1])) n.fail("band_Hz", expected);
    n.finish();
    ForcePsd psd = line_load_table(flow, band[0], band[1]);
    const double variance = psd.variance();
    if (!(variance > 0 && std::isfinite(variance)))
        n.fail("gap_velocity_m_per_s", "a flow whose line load has a finite, non-zero variance over the band");
    return psd;
}

// {"type": "random", "direction", "psd": {"frequency_Hz": [...], "N2_per_Hz": [...]}, "seed"}; on
// the fe tube at a "node", or over "span_m": [x0, x1] with "correlation_length_m", the PSD then
// per unit length ("N2_per_m2_per_Hz"). In place of "psd", a named "cross_flow" spectrum: a
// line load, over a span of the fe tube, or on the 2-DOF tube as its resultant over
// "loaded_length_m".
void read_random_force(ConfigNode& n, RunSpec& spec) {
    RandomForceSpec r;
    // "yz": the same spectrum in both directions, two independent forces (turbulence buffets a
    // tube in cross flow both ways: lift and drag).
    const std::string direction = n.choice("direction", "z", {"y", "z", "yz"});
    const bool flow = n.has("cross_flow");
    if (flow && n.has("psd")) n.fail("cross_flow", "either a \"psd\" table or a \"cross_flow\" spectrum, not both");
    int node = -1;
    double x0 = 0, x1 = 0, lambda = 0, resultant = 1;
    const bool span = spec.fe && n.has("span_m");
    if (spec.fe && span) {
        const double L = spec.fe->beam.length_m;
        const std::string expected = fmt::format("[x0, x1] with 0 <= x0 < x1 <= {:g} m (along the tube from node 0)", L);
        const std::vector<double> v = read_numbers(n, "span_m", "m", closed(0.0, L), expected);
        if (v.size() != 2 || !(v[0] < v[1])) n.fail("span_m", expected);
        x0 = v[0];
        x1 = v[1];
        lambda = n.required_number("correlation_length_m", "m", positive());
    } else if (spec.fe) {
        if (flow) n.fail("span_m", "the span [x0, x1] (m) the cross flow's line load acts over");
        node = static_cast<int>(n.integer("node", -1, 0, spec.fe->beam.nodes() - 1));
        if (node < 0) n.fail("node", fmt::format("the node the force acts on, 0..{} (or a \"span_m\")", spec.fe->beam.nodes() - 1));
    } else {
        for (const char* key : {"node", "span_m"})
            if (n.has(key)) n.fail(key, fmt::format("no \"{}\": the 2-DOF tube has one node (set tube.model = \"fe\")", key));
        if (flow) {
            // The tube as a rigid length under the line load: its resultant's PSD is the line
            // load's times the correlated length squared (docs/RANDOM.md).
            const double Le = n.required_number("loaded_length_m", "m", positive());
            resultant = correlated_length_squared(Le, n.required_number("correlation_length_m", "m", positive()));
        } else {
            for (const char* key : {"loaded_length_m", "correlation_length_m"})
                if (n.has(key)) n.fail(key, fmt::format("no \"{}\" without a \"cross_flow\" spectrum", key));
        }
    }
    if (flow) {
        r.psd = read_cross_flow(n.object("cross_flow"), spec);
        for (double& v : r.psd.N2_per_Hz) v *= resultant;
        if (!std::isfinite(r.psd.variance())) n.fail("loaded_length_m", "a loaded length whose resultant has a finite variance");
    } else {
        r.psd = read_psd_table(n.object("psd"), span);
    }
    // Each entry its own stream of the seed: two entries with one seed are independent forces.
    const auto seed = static_cast<std::uint64_t>(n.integer("seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
    // "yz" forces correlated at every frequency (cross-spectrum yz_correlation S, coherence its
    // square): each direction shares a part of weight |rho| with the other (RandomForceSpec).
    if (direction != "yz" && n.has("yz_correlation"))
        n.fail("yz_correlation", "no \"yz_correlation\" unless \"direction\" is \"yz\"");
    const double rho = n.number("yz_correlation", "1", 0.0, closed(-1.0, 1.0));
    n.finish();
    // The forces read so far: this one's stream of the seed.
    const auto forces = [&] { return spec.random_forces.size() + (spec.fe ? spec.fe->random_loads.size() : 0); };
    r.shared_weight = std::abs(rho);
    r.shared_seed = derive_seed(seed, forces() + kSharedStream);
    for (const int d : {0, 1}) {
        if (direction.find(d == 0 ? 'y' : 'z') == std::string::npos) continue;
        r.direction = d;
        r.shared_sign = d == 1 && rho < 0 ? -1.0 : 1.0;
        r.seed = derive_seed(seed, forces());
        if (!spec.fe) spec.random_forces.push_back(r);
        else if (!span) spec.fe->random_loads.push_back(point_load(r, node));
        else {
            try {
                spec.fe->random_loads.push_back(span_load(spec.fe->beam, r, x0, x1, lambda));
            } catch (const std::invalid_argument&) {
                n.fail("span_m", "a span holding at least one node");
            }
        }
    }
}

void read_excitation(std::vector<ConfigNode> items, RunSpec& spec) {
    for (ConfigNode& n : items) {
        if (n.choice("type", "harmonic", {"harmonic", "random"}) == "random") {
            read_random_force(n, spec);
            continue;
        }
        Harmonic h;
        int node = -1;
        if (spec.fe) node = static_cast<int>(n.integer("node", -1, 0, spec.fe->beam.nodes() - 1));
        if (spec.fe && node < 0) n.fail("node", fmt::format("the node the force acts on, 0..{}", spec.fe->beam.nodes() - 1));
        if (!spec.fe && n.has("node")) n.fail("node", "no \"node\": the 2-DOF tube has one (set tube.model = \"fe\")");
        h.direction = n.choice("direction", "z", {"y", "z"}) == "y" ? 0 : 1;
        h.amplitude_N = n.number("amplitude_N", "N", 0.0, any_number());
        h.frequency_Hz = n.number("frequency_Hz", "Hz", 0.0, non_negative());
        h.phase_rad = n.number("phase_rad", "rad", 0.0, any_number());
        h.waveform = n.choice("waveform", "sine", {"sine", "cosine"}) == "sine" ? Harmonic::Waveform::sine
                                                                              : Harmonic::Waveform::cosine;
        h.start_s = n.number("start_s", "s", 0.0, non_negative());
        // Absent means "for the whole run"; JSON has no infinity.
        if (n.has("duration_s")) h.duration_s = n.number("duration_s", "s", 0.0, non_negative());
        else n.raw("duration_s");
        n.declare_unit("duration_s", "s");
        n.finish();
        if (spec.fe) spec.fe->forces.push_back({node, h});
        else spec.excitation.harmonics.push_back(h);
    }
}

// Loose supports of the finite-element tube: each item is the "support" block with the item's
// own keys merged over it, plus its node and type.
void read_fe_supports(const nlohmann::json& doc, nlohmann::json& resolved, RunSpec& spec,
                      const std::shared_ptr<UnitMap>& units) {
    const nlohmann::json empty = nlohmann::json::object();
    const nlohmann::json& common = doc.contains("support") ? doc["support"] : empty;
    const nlohmann::json* list = doc.contains("supports") ? &doc["supports"] : nullptr;
    if (!list || !list->is_array() || list->empty())
        throw ConfigError("/supports", "config error at /supports: expected a list of loose supports for the fe tube");
    resolved["supports"] = nlohmann::json::array();
    for (std::size_t i = 0; i < list->size(); ++i) {
        const std::string path = fmt::format("/supports/{}", i);
        if (!(*list)[i].is_object()) throw ConfigError(path, fmt::format("config error at {}: expected an object", path));
        nlohmann::json item = common;
        item.merge_patch((*list)[i]);
        // The resolved config keeps the item as given: its values over the resolved "support"
        // block, so that a sweep axis on /support/... still reaches every support when the
        // stored config is run again.
        resolved["supports"].push_back((*list)[i]);
        nlohmann::json merged_resolution;
        ConfigNode n(&item, merged_resolution, path, units);
        LooseSupport s;
        s.node = static_cast<int>(n.integer("node", -1, 0, spec.fe->beam.nodes() - 1));
        if (s.node < 0) n.fail("node", fmt::format("the support's node, 0..{}", spec.fe->beam.nodes() - 1));
        s.fluid = spec.fluid;
        s.film = spec.film;
        read_support(std::move(n), s.params);
        spec.fe->supports.push_back(s);
    }
}

}  // namespace

RunConfig parse_run_config(const nlohmann::json& doc) {
    RunConfig out;
    RunSpec& s = out.spec;
    ConfigNode root(&doc, out.resolved, "");
    root.text("description", "");
    read_tube(root.object("tube"), s);
    read_support(root.object("support"), s.support);
    read_fluid(root.object("fluid"), s.fluid);
    read_film(root.object("film"), s.film);
    root.raw("supports");
    if (s.fe) read_fe_supports(doc, out.resolved, s, root.units());
    else if (root.has("supports")) root.fail("supports", "no \"supports\" list: the 2-DOF tube has one \"support\"");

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
    if (s.fe && s.initial.squaredNorm() > 0) init.fail("y_m", "an fe tube starting at rest (all initial values 0)");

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
    if (!random_forces_realisable(s, s.integration.duration_s))
        integ.fail("duration_s", fmt::format("a random force realised over the run in at most {} samples "
                                             "({} per cycle of its highest frequency)",
                                             numerics::kMaxRandomSamples, numerics::kRandomSamplesPerCycle));
    integ.finish();
    // Fixed-step RK4 is unstable beyond w dt = 2.8; contact must be resolved well inside that.
    // The 2-DOF tube on its contact spring is the stiffest oscillator the step must follow. The
    // adaptive scheme's controller finds its own steps (dt_s is only its largest).
    if (!s.fe && !adaptive) {
        const double k = s.tube6 ? std::max(s.tube6->stiffness[1], s.tube6->stiffness[2]) : s.tube.stiffness_N_per_m;
        const double m = s.tube6 ? std::min(s.tube6->mass[1], s.tube6->mass[2]) : s.tube.mass_kg;
        const double w = std::sqrt((k + s.support.K_N_per_m) / m);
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
    if (const nlohmann::json* nodes = output.raw("node_histories")) {
        const std::string expected = s.fe ? fmt::format("a list of node indices 0..{}", s.fe->beam.nodes() - 1)
                                          : std::string("no \"node_histories\": only the fe tube has nodes");
        if (!s.fe || !nodes->is_array()) output.fail("node_histories", expected);
        for (const auto& v : *nodes) {
            if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() >= s.fe->beam.nodes())
                output.fail("node_histories", expected);
            s.fe->history_nodes.push_back(v.get<int>());
        }
    }
    output.finish();
    root.finish();
    out.units = *root.units();
    return out;
}

}  // namespace hxtube
