// The `frequency_response` analysis: a stepped-sine sweep or a continued branch of periodic
// orbits per point (the paper's Fig. 6 and 7), zeta by eq. (22), and the amplitude-frequency
// curve as a table.
#include <fmt/format.h>

#include <cmath>

#include "analyses/analysis.hpp"
#include "hxtube/analyses/frequency_response.hpp"
#include "hxtube/loads/harmonic_load.hpp"

namespace hxtube {

namespace {

using nlohmann::json;
using FR = FrequencyResponse;
using FP = FrequencyPoint;

const std::vector<ColumnOf<FR>>& frequency_response_columns() {
    static const std::vector<ColumnOf<FR>> c{
        float_column<FR>("resonant_frequency_Hz", "Hz", "frequency of the largest steady response",
                         [](const FR& r) { return r.resonant_frequency_Hz; }),
        float_column<FR>("peak_amplitude_m", "m", "largest steady displacement amplitude along the excitation",
                         [](const FR& r) { return r.peak_amplitude_m; }),
        float_column<FR>("half_power_low_Hz", "Hz", "lower 0.707-amplitude frequency",
                         [](const FR& r) { return r.half_power_low_Hz; }),
        float_column<FR>("half_power_high_Hz", "Hz", "upper 0.707-amplitude frequency",
                         [](const FR& r) { return r.half_power_high_Hz; }),
        float_column<FR>("zeta", "1", "equivalent damping ratio, eq. (22); NaN when not measurable",
                         [](const FR& r) { return r.zeta; }),
        string_column<FR>("zeta_status", 48, "ok, or why zeta is NaN", [](const FR& r) { return r.zeta_status; }),
        int_column<FR>("frequency_steps", "integration steps of the frequency response", [](const FR& r) { return r.steps; }),
        float_column<FR>("zeta_downward", "1", "shooting: zeta on the branch a downward stepped sine follows (zeta: upward)",
                         [](const FR& r) { return r.zeta_downward; }),
        int_column<FR>("folds", "shooting: folds of the branch in the band", [](const FR& r) { return r.folds; }),
        float_column<FR>("fold_upward_Hz", "Hz", "shooting: the fold where an upward stepped sine jumps; NaN: none",
                         [](const FR& r) { return r.fold_upward_Hz; }),
        float_column<FR>("fold_downward_Hz", "Hz", "shooting: the fold where a downward stepped sine jumps; NaN: none",
                         [](const FR& r) { return r.fold_downward_Hz; }),
        float_column<FR>("period_doubling_Hz", "Hz",
                         "shooting: first frequency with a Floquet multiplier below -1 (period doubling); NaN: none",
                         [](const FR& r) { return r.period_doubling_Hz; }),
        float_column<FR>("symmetry_breaking_Hz", "Hz",
                         "shooting on the half-period map: first frequency where the symmetric orbit is unstable to "
                         "asymmetric ones (a multiplier of the half map below -1); NaN: none",
                         [](const FR& r) { return r.symmetry_breaking_Hz; }),
        int_column<FR>("frequency_fallbacks", "shooting: branch points time-marched where Newton failed",
                       [](const FR& r) { return r.fallbacks; }),
    };
    return c;
}

const std::vector<ColumnOf<FP>>& frequency_curve_columns() {
    static const std::vector<ColumnOf<FP>> c{
        float_column<FP>("frequency_Hz", "Hz", "excitation frequency", [](const FP& p) { return p.frequency_Hz; }),
        float_column<FP>("amplitude_m", "m", "steady displacement amplitude along the excitation",
                         [](const FP& p) { return p.amplitude_m; }),
        int_column<FP>("cycles", "excitation cycles run at this frequency", [](const FP& p) { return p.cycles; }),
        int_column<FP>("steady", "1 if the steady-state test passed or the periodic orbit converged",
                       [](const FP& p) { return p.steady ? 1 : 0; }),
        int_column<FP>("stable", "1 stable, 0 unstable (Floquet multipliers), -1 unknown (not settled)",
                       [](const FP& p) { return p.stable; }),
        float_column<FP>("max_multiplier", "1", "largest Floquet multiplier modulus (shooting; NaN for the stepped sine)",
                         [](const FP& p) { return p.max_multiplier; }),
        float_column<FP>("arclength", "1", "position along the continued branch, scaled units (shooting)",
                         [](const FP& p) { return p.arclength; }),
        string_column<FP>("method", 16, "stepped_sine, shooting, or time_marching (where Newton failed)",
                          [](const FP& p) { return p.method; }),
    };
    return c;
}

FrequencyResponseOptions read_options(ConfigNode& n, const json& base) {
    FrequencyResponseOptions o;
    o.method = n.choice("method", "stepped_sine", {"stepped_sine", "shooting"}) == "shooting" ? FrequencyMethod::shooting
                                                                                               : FrequencyMethod::stepped_sine;
    const json* band = n.raw("band_Hz");
    if (band) {
        if (!band->is_array() || band->size() != 2 || !(*band)[0].is_number() || !(*band)[1].is_number() ||
            !((*band)[0].get<double>() > 0) || !((*band)[1].get<double>() > (*band)[0].get<double>()))
            n.fail("band_Hz", "[low, high] with 0 < low < high");
        o.f_start_Hz = (*band)[0].get<double>();
        o.f_stop_Hz = (*band)[1].get<double>();
    }
    o.num = static_cast<int>(n.integer("num", o.num, 3, 100000));
    if (o.method == FrequencyMethod::shooting && n.has("refine_levels"))
        n.fail("refine_levels", "no refine_levels with method \"shooting\" (its peak and half-power points are found by "
                                "root finding on the branch)");
    if (o.method == FrequencyMethod::shooting && n.has("sweep"))
        n.fail("sweep", "no sweep direction with method \"shooting\" (its branch gives both: zeta and zeta_downward)");
    if (o.method == FrequencyMethod::stepped_sine) {
        o.refine_levels = static_cast<int>(n.integer("refine_levels", o.refine_levels, 0, 20));
        o.downward = n.choice("sweep", "up", {"up", "down"}) == "down";
    }
    o.excitation_index = static_cast<int>(n.integer("excitation_index", 0, 0, 1000));
    o.block_cycles = static_cast<int>(n.integer("block_cycles", o.block_cycles, 1, 100000));
    o.steady_rtol = n.number("steady_rtol", "1", o.steady_rtol, {0.0, 1.0, true, true});
    o.steady_blocks = static_cast<int>(n.integer("steady_blocks", o.steady_blocks, 1, 1000));
    o.min_cycles = static_cast<int>(n.integer("min_cycles", o.min_cycles, 1, 10'000'000));
    o.max_cycles = static_cast<int>(n.integer("max_cycles", o.max_cycles, o.min_cycles, 10'000'000));
    if (n.has("shooting") && o.method != FrequencyMethod::shooting)
        n.fail("shooting", "no shooting options unless method is \"shooting\"");
    if (o.method == FrequencyMethod::shooting) {
        ConfigNode sh = n.object("shooting");
        o.shooting.newton_tol = sh.number("newton_tol", "1", o.shooting.newton_tol, {1e-14, 1e-3, true, true});
        o.shooting.max_newton = static_cast<int>(sh.integer("max_newton", o.shooting.max_newton, 1, 1000));
        o.shooting.fd_step = sh.number("fd_step", "1", o.shooting.fd_step, {1e-10, 1e-2, true, true});
        o.max_arclength_step = sh.number("max_arclength_step", "1", o.max_arclength_step, {1e-3, 100.0, true, true});
        o.max_branch_points = static_cast<int>(sh.integer("max_branch_points", o.max_branch_points, 3, 100000));
        o.shooting.half_period_symmetry = sh.boolean("half_period_symmetry", o.shooting.half_period_symmetry);
    }
    const json* ex = base.contains("excitation") ? &base["excitation"] : nullptr;
    if (!ex || static_cast<int>(ex->size()) <= o.excitation_index)
        n.fail("excitation_index", "the index of a harmonic in the base config's excitation list");
    return o;
}

class FrequencyResponseAnalysis final : public Analysis {
public:
    explicit FrequencyResponseAnalysis(const FrequencyResponseOptions& o) : o_(o) {}

    std::string name() const override { return "frequency_response"; }
    std::string description() const override {
        return "frequency response of the 2-DOF tube (stepped sine, or periodic orbits by shooting and continuation) and zeta by the half-power points, eq. (22)";
    }
    std::vector<ColumnGroup> column_groups() const override {
        return {{"frequency_response", "", columns_of(frequency_response_columns())}};
    }
    std::vector<TableSpec> table_specs() const override {
        return {table_spec("frequency_response",
                           "the amplitude-frequency curves, one row per (point, frequency), present when the analysis runs",
                           frequency_curve_columns())};
    }

    void validate(const SweepPoint& p) const override {
        // A stepped sine on the 2-DOF tube's one mode.
        require(p, "/analyses/frequency_response", {.two_dof = true, .periodic = true});
        if (!harmonic_at(p.spec.loads, o_.excitation_index))
            throw ConfigError::at("/analyses/frequency_response/excitation_index",
                              "a point has no such harmonic");
        if (o_.method == FrequencyMethod::shooting) validate_shooting(p);
    }

    double planned_steps(const SweepPoint& p) const override { return ::hxtube::planned_steps(p.spec, o_); }

    void run(const SweepPoint& p, PointOutput& out) const override {
        const FR fr = frequency_response(p.spec, o_);
        fill_row(out.row, frequency_response_columns(), fr);
        append_rows(out, "frequency_response", json::array({p.id}), frequency_curve_columns(), fr.curve);
        if (fr.status != StepStatus::ok) out.failure = std::string("frequency response: ") + describe(fr.status);
    }

private:
    // Shooting needs a smooth period map (fixed steps: an adaptive step sequence would jump
    // with the start) and a force periodic in the stepped harmonic's period.
    void validate_shooting(const SweepPoint& p) const {
        const std::string at = "/analyses/frequency_response/method";
        auto fail = [&](const std::string& why) {
            throw ConfigError::at(at, fmt::format("point {}: \"shooting\" {}", p.id, why));
        };
        if (traits(p.spec.integration.scheme).adaptive)
            fail("needs a fixed-step scheme (integration.scheme rk4_*): Newton differences whole periods, and an "
                 "adaptive step sequence is not smooth in the start");
        const Loads& loads = p.spec.loads;
        for (std::size_t i = 0; i < loads.size(); ++i) {
            if (static_cast<int>(i) == o_.excitation_index) {
                const Harmonic& h = harmonic(loads, o_.excitation_index);
                if (h.start_s != 0 || std::isfinite(h.duration_s))
                    fail("needs the stepped harmonic on from t = 0 for ever (no start_s or duration_s)");
            } else if (loads[i]->acts_in(0) || loads[i]->acts_in(1)) {
                fail(fmt::format("needs the stepped harmonic to be the only force (excitation {} is another)", i));
            }
        }
    }

    FrequencyResponseOptions o_;
};

}  // namespace

HXTUBE_REGISTER_ANALYSIS("frequency_response", 1, [](ConfigNode& n, const json& base) -> std::unique_ptr<Analysis> {
    return std::make_unique<FrequencyResponseAnalysis>(read_options(n, base));
});

}  // namespace hxtube
