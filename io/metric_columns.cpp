#include "metric_columns.hpp"

#include <stdexcept>

namespace hxtube {

namespace {
using M = ImpactMetrics;
// Means over the impacts are undefined (NaN) without any.
double over_impacts(const M& m, double value) { return m.impacts.empty() ? NAN : value; }
}  // namespace

namespace {
std::vector<ColumnOf<ImpactMetrics>>& metric_columns() {
    static std::vector<ColumnOf<M>> c{
        float_column<M>("max_normal_force_N", "N", "peak compressive normal force (film or contact): the largest -Fn",
                        [](const M& m) { return m.max_normal_force_N; }),
        float_column<M>("max_tangential_force_N", "N", "peak |Ft|", [](const M& m) { return m.max_tangential_force_N; }),
        float_column<M>("max_penetration_m", "m", "largest solid deflection Xw in contact",
                        [](const M& m) { return m.max_penetration_m; }),
        float_column<M>("centre_pass_deflection_m", "m",
                        "largest film deflection |Xw| at a step passing the hole's centre off it (> 0: a fixed "
                        "step's result depends on the step there; docs/ACCURACY.md)",
                        [](const M& m) { return m.centre_pass_deflection_m; }),
        float_column<M>("normal_force_at_roughness_entry_N", "N",
                        "compressive normal force when the tube centre first reaches Cr - hs - hr",
                        [](const M& m) { return m.normal_force_at_roughness_entry_N; }),
        int_column<M>("contact_count", "intervals of compressive solid force (impacts)",
                      [](const M& m) { return m.contact_count; }),
        int_column<M>("sliding_reversal_count", "sign changes of the slip velocity near the wall",
                      [](const M& m) { return m.sliding_reversal_count; }),
        float_column<M>("contact_time_fraction", "1", "fraction of the metrics window in contact",
                        [](const M& m) { return m.contact_time_fraction; }),
        float_column<M>("wear_work_rate_W", "W", "time mean of |Fn_contact| |v_slip|",
                        [](const M& m) { return m.wear_work_rate_W; }),
        float_column<M>("mean_impact_force_N", "N", "mean of the impacts' peak forces (NaN without impacts)",
                        [](const M& m) { return over_impacts(m, m.mean_impact_force_N); }),
        float_column<M>("rms_impact_force_N", "N", "RMS of the impacts' peak forces (NaN without impacts)",
                        [](const M& m) { return over_impacts(m, m.rms_impact_force_N); }),
        float_column<M>("mean_impact_duration_s", "s", "mean impact duration (NaN without impacts)",
                        [](const M& m) {
                            double d = 0;
                            for (const ImpactRecord& im : m.impacts) d += im.duration_s;
                            return over_impacts(m, d / static_cast<double>(m.impacts.size()));
                        }),
        float_column<M>("max_displacement_m", "m", "peak distance e of the tube centre from the hole's centre",
                        [](const M& m) { return m.max_displacement_m; }),
        float_column<M>("max_displacement_over_clearance", "1",
                        "peak e / Cr: 1 at the wall, above 1 into it (NaN for a support without a clearance)",
                        [](const M& m) { return m.max_displacement_m / m.clearance_m; }),
        float_column<M>("rms_displacement_m", "m", "RMS of e over the metrics window, sqrt(mean(y^2 + z^2))",
                        [](const M& m) { return m.rms_displacement_m; }),
        float_column<M>("metrics_window_s", "s", "length of the metrics window", [](const M& m) { return m.window_s; }),
    };
    return c;
}
}  // namespace

const std::vector<ColumnOf<ImpactMetrics>>& impact_metric_columns() { return metric_columns(); }

bool register_impact_metric_column(ColumnOf<ImpactMetrics> column) {
    for (const auto& c : metric_columns())
        if (c.column.name == column.column.name) throw std::logic_error("metric column " + c.column.name + " declared twice");
    metric_columns().push_back(std::move(column));
    return true;
}

const std::vector<ColumnOf<ImpactRecord>>& impact_record_columns() {
    using R = ImpactRecord;
    static const std::vector<ColumnOf<R>> c{
        float_column<R>("start_s", "s", "onset time", [](const R& r) { return r.start_s; }),
        float_column<R>("duration_s", "s", "duration of compressive contact", [](const R& r) { return r.duration_s; }),
        float_column<R>("peak_force_N", "N", "peak compressive normal force", [](const R& r) { return r.peak_force_N; }),
        float_column<R>("impulse_N_s", "N s", "integral of the compressive normal force", [](const R& r) { return r.impulse_N_s; }),
        float_column<R>("impact_velocity_m_per_s", "m/s", "normal velocity at onset",
                        [](const R& r) { return r.impact_velocity_m_per_s; }),
    };
    return c;
}

const ColumnOf<ImpactMetrics>& impact_metric_column(const std::string& name) {
    for (const auto& c : impact_metric_columns())
        if (c.column.name == name) return c;
    throw std::logic_error("no impact metric column \"" + name + "\"");
}

const std::vector<ColumnOf<SpectrumRow>>& spectrum_columns() {
    using R = SpectrumRow;
    static const std::vector<ColumnOf<R>> c{
        float_column<R>("frequency_Hz", "Hz", "frequency (0 to the Nyquist frequency in steps of the resolution)",
                        [](const R& r) { return r.f; }),
        float_column<R>("psd_y_m2_per_Hz", "m2/Hz", "one-sided PSD of the support node's y displacement (Welch)",
                        [](const R& r) { return r.y; }),
        float_column<R>("psd_z_m2_per_Hz", "m2/Hz", "one-sided PSD of the support node's z displacement (Welch)",
                        [](const R& r) { return r.z; }),
    };
    return c;
}

const std::vector<ColumnOf<ImpactForceBin>>& impact_force_columns() {
    using B = ImpactForceBin;
    static const std::vector<ColumnOf<B>> c{
        float_column<B>("force_low_N", "N", "lower edge of the bin of impact peak forces", [](const B& b) { return b.low_N; }),
        float_column<B>("force_high_N", "N", "upper edge (the last bin's: the largest peak)", [](const B& b) { return b.high_N; }),
        int_column<B>("count", "impacts whose peak force is in the bin", [](const B& b) { return b.count; }),
        float_column<B>("exceedance_rate_per_s", "1/s",
                        "impacts per second whose peak force reaches force_low_N (the exceedance curve)",
                        [](const B& b) { return b.exceedance_rate_per_s; }),
    };
    return c;
}

std::vector<SpectrumRow> spectrum_rows(const ResponseSpectrum& s) {
    std::vector<SpectrumRow> rows;
    for (std::size_t i = 0; i < s.frequency_Hz.size(); ++i) rows.push_back({s.frequency_Hz[i], s.psd_y[i], s.psd_z[i]});
    return rows;
}

}  // namespace hxtube
