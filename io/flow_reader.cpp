#include "flow_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "hxtube/loads/fluidelastic_load.hpp"
#include "hxtube/physics/beam_fe.hpp"

namespace hxtube {

namespace {

constexpr double kMaxVelocity_m_per_s = 1e3;
constexpr double kMaxReducedVelocity = 1e6;

// `connors_K`: one value or [low, high].
void read_connors(ConfigNode& n, double& lo, double& hi) {
    const nlohmann::json* j = n.raw("connors_K");
    n.declare_unit("connors_K", "1");
    if (!j) return;
    const char* expected = "Connors' constant K > 0, or a range [low, high] with 0 < low <= high";
    if (j->is_number()) lo = hi = j->get<double>();
    else if (j->is_array() && j->size() == 2 && (*j)[0].is_number() && (*j)[1].is_number()) {
        lo = (*j)[0].get<double>();
        hi = (*j)[1].get<double>();
    } else n.fail("connors_K", expected);
    if (!(lo > 0 && lo <= hi && hi < 1e6)) n.fail("connors_K", expected);
}

FluidelasticModel read_model(ConfigNode n, const FluidelasticModel& fallback) {
    if (n.empty()) {
        n.finish();
        return fallback;
    }
    FluidelasticModel m;
    const std::string kind = n.choice("model", "damping_stiffness", {"damping_stiffness", "time_lag"});
    if (kind == "time_lag") {
        m.kind = FluidelasticModel::Kind::time_lag;
        m.C_d = n.required_number("C_d", "1", any_number());
        m.C_k = n.required_number("C_k", "1", any_number());
        m.mu = n.required_number("mu", "1", positive());
    } else {
        m.kind = FluidelasticModel::Kind::damping_stiffness;
        CoefficientTable& t = m.table;
        t.reduced_velocity = n.numbers("reduced_velocity", "1", closed(0.0, kMaxReducedVelocity),
                                       "at least two reduced velocities U/(f D) >= 0, strictly increasing");
        if (!std::is_sorted(t.reduced_velocity.begin(), t.reduced_velocity.end(), std::less_equal<>()))
            n.fail("reduced_velocity", "strictly increasing reduced velocities");
        const std::string same = fmt::format("{} coefficients, one per reduced velocity", t.reduced_velocity.size());
        t.C_d = n.numbers("C_d", "1", any_number(), same);
        t.C_k = n.numbers("C_k", "1", any_number(), same);
        if (t.C_d.size() != t.reduced_velocity.size()) n.fail("C_d", same);
        if (t.C_k.size() != t.reduced_velocity.size()) n.fail("C_k", same);
    }
    n.finish();
    return m;
}

// The density: given, or a two-phase flow's homogeneous mixture density from its void fraction,
// alpha rho_g + (1 - alpha) rho_l (the named choice: no slip between the phases); `fallback`
// where neither is given (a zone's default, the flow's), or required where it is NaN.
double read_density(ConfigNode& n, double fallback) {
    constexpr double kMaxFlowDensity = 1e5;
    if (!n.has("void_fraction")) {
        if (std::isnan(fallback)) return n.required_number("density_kg_per_m3", "kg/m^3", closed(0.0, kMaxFlowDensity));
        return n.number("density_kg_per_m3", "kg/m^3", fallback, closed(0.0, kMaxFlowDensity));
    }
    if (n.has("density_kg_per_m3")) n.fail("density_kg_per_m3", "no density_kg_per_m3 with void_fraction (they give it)");
    const double alpha = n.required_number("void_fraction", "1", closed(0.0, 1.0));
    const double liquid = n.required_number("liquid_density_kg_per_m3", "kg/m^3", closed(0.0, kMaxFlowDensity));
    const double gas = n.required_number("gas_density_kg_per_m3", "kg/m^3", closed(0.0, kMaxFlowDensity));
    return alpha * gas + (1 - alpha) * liquid;
}

// A zone's own values, each defaulting to the flow's (`base`).
FlowZone read_zone(ConfigNode n, const FlowZone& base, double span_m) {
    FlowZone z = base;
    z.from_m = n.required_number("from_m", "m", closed(0.0, span_m));
    z.to_m = n.required_number("to_m", "m", closed(0.0, span_m));
    if (z.to_m <= z.from_m) n.fail("to_m", fmt::format("the zone's end beyond its start {:g} m", z.from_m));
    z.velocity_ratio = n.number("velocity_ratio", "1", 1.0, closed(0.0, 1e3));
    z.density_kg_per_m3 = read_density(n, base.density_kg_per_m3);
    read_connors(n, z.connors_K_low, z.connors_K_high);
    z.fluidelastic = read_model(n.object("fluidelastic"), base.fluidelastic);
    n.finish();
    return z;
}

double read_gap_velocity(ConfigNode& n) {
    const bool gap = n.has("gap_velocity_m_per_s"), free = n.has("free_stream_velocity_m_per_s");
    if (gap == free)
        n.fail("gap_velocity_m_per_s", "one of gap_velocity_m_per_s (U_p) or free_stream_velocity_m_per_s with pitch_ratio");
    if (gap) {
        if (n.has("pitch_ratio")) n.fail("pitch_ratio", "no pitch_ratio with gap_velocity_m_per_s (it is U_p itself)");
        return n.required_number("gap_velocity_m_per_s", "m/s", closed(0.0, kMaxVelocity_m_per_s));
    }
    const double U = n.required_number("free_stream_velocity_m_per_s", "m/s", closed(0.0, kMaxVelocity_m_per_s));
    const double P = n.required_number("pitch_ratio", "1", {1.0, 100.0, true, false});
    return gap_velocity(U, P);
}

}  // namespace

void read_flow(ConfigNode n, RunSpec& spec) {
    if (n.empty()) return;  // no flow
    const double D = spec.tube->outer_diameter_m(spec);
    const BeamModel* beam = spec.tube->load_nodes().beam;
    auto flow = std::make_shared<Flow>();
    flow->gap_velocity_m_per_s = read_gap_velocity(n);
    FlowZone base;
    base.density_kg_per_m3 = read_density(n, std::numeric_limits<double>::quiet_NaN());
    const std::string dirs = n.choice("acts_in", "yz", {"yz", "y", "z"});
    flow->acts_in = {dirs != "z", dirs != "y"};
    flow->max_displacement_m = n.number("max_displacement_m", "m", D, positive());
    flow->reduced_velocity_frequency_Hz = n.number("reduced_velocity_frequency_Hz", "Hz", 0.0, non_negative());
    read_connors(n, base.connors_K_low, base.connors_K_high);
    base.fluidelastic = read_model(n.object("fluidelastic"), {});
    if (beam) {
        if (n.has("loaded_length_m"))
            n.fail("loaded_length_m", "no loaded_length_m on a tube with a span: its flow is given by zones (default: all of it)");
        base.to_m = beam->length_m;
        for (ConfigNode& z : n.objects("zones")) flow->zones.push_back(read_zone(z, base, beam->length_m));
        if (flow->zones.empty()) flow->zones.push_back(base);
    } else {
        if (n.has("zones"))
            n.fail("zones", fmt::format("no zones on the {} tube: its flow acts over loaded_length_m", spec.tube->name()));
        base.to_m = n.required_number("loaded_length_m", "m", {0.0, 1e3, true, false});
        flow->zones.push_back(base);
    }
    n.finish();
    spec.flow = flow;
    if (flow->has_forces()) spec.loads.push_back(std::make_shared<FluidelasticLoad>(flow, D));
}

}  // namespace hxtube
