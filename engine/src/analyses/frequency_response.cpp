#include "hxtube/analyses/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "hxtube/core/numerics.hpp"
#include "hxtube/loads/harmonic_load.hpp"

namespace hxtube {

SettledFrequency settle_frequency(const RunSpec& base, const FrequencyResponseOptions& o, double f,
                                  Trajectory<Tube2Dof> tr, double t0) {
    RunSpec spec = base;
    spec.loads = at_frequency(spec.loads, o.excitation_index, f);
    const int dir = harmonic(spec.loads, o.excitation_index).direction;
    const Tube2Dof sys = make_tube_2dof(spec);
    // A whole number of steps per cycle, no coarser than the configured step.
    const double period = 1.0 / f;
    const auto per_cycle = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::ceil(period / spec.integration.dt_s - numerics::kStepsPerCycleSlack)));
    const double dt = period / static_cast<double>(per_cycle);
    restart(sys, tr, t0, dt);
    // Each block to its end time: fixed steps of dt, or the adaptive scheme with dt_s its largest.
    Integrator<Tube2Dof> integrator = make_integrator(sys, spec.integration, dt);

    SettledFrequency out;
    out.point.frequency_Hz = f;
    std::vector<double> blocks;  // every block's amplitude at this frequency
    while (out.point.cycles < o.max_cycles) {
        double lo = INFINITY, hi = -INFINITY;
        auto observe = [&](const auto& s) {
            lo = std::min(lo, s.x[dir]);
            hi = std::max(hi, s.x[dir]);
        };
        const IntegrateResult r = integrator.advance_to(sys, tr, tr.t + o.block_cycles * period, observe);
        out.run.steps += r.steps;
        out.run.status = r.status;
        if (r.status != StepStatus::ok) break;
        out.point.cycles += o.block_cycles;
        const double amplitude = 0.5 * (hi - lo);
        out.point.amplitude_m = amplitude;
        blocks.push_back(amplitude);
        const auto window = static_cast<std::size_t>(o.steady_blocks) + 1;
        if (out.point.cycles >= o.min_cycles && blocks.size() >= window) {
            const auto [lo_it, hi_it] = std::minmax_element(blocks.end() - static_cast<std::ptrdiff_t>(window), blocks.end());
            if (*hi_it - *lo_it <= o.steady_rtol * amplitude) {
                out.point.steady = true;
                out.point.stable = 1;
                break;
            }
        }
    }
    out.end = tr;
    out.evaluations = integrator.evaluations();
    return out;
}

namespace {

// Steps per period at the band's lowest frequency, as a double: a hostile band would overflow an int.
double steps_at_lowest(const RunSpec& base, const FrequencyResponseOptions& o) {
    return std::max(1.0, std::ceil(1.0 / (o.f_start_Hz * base.integration.dt_s) - numerics::kStepsPerCycleSlack));
}

}  // namespace

// The sweep's planned-steps cap has refused a count beyond an int before a branch is run.
int steps_per_period(const RunSpec& base, const FrequencyResponseOptions& o) {
    return static_cast<int>(std::min(steps_at_lowest(base, o), 2e9));
}

double planned_steps(const RunSpec& base, const FrequencyResponseOptions& o) {
    const double per_cycle = steps_at_lowest(base, o);
    // Shooting: each branch point's Newton iterations and its five differenced periods.
    if (o.method == FrequencyMethod::shooting)
        return static_cast<double>(o.max_branch_points) * (o.shooting.max_newton + 6) * per_cycle;
    const double frequencies = o.num + static_cast<double>(numerics::kMaxRefinedPerLevel) * o.refine_levels;
    return frequencies * o.max_cycles * per_cycle;
}

void set_half_power(FrequencyResponse& fr, const HalfPower& h) {
    fr.resonant_frequency_Hz = h.resonant_frequency_Hz;
    fr.peak_amplitude_m = h.peak_amplitude_m;
    fr.half_power_low_Hz = h.low_Hz;
    fr.half_power_high_Hz = h.high_Hz;
    fr.zeta = h.zeta;
    fr.zeta_status = h.status;
}

FrequencyResponse frequency_response(const RunSpec& base, const FrequencyResponseOptions& o) {
    if (o.method == FrequencyMethod::shooting) return shooting_response(base, o);
    FrequencyResponse fr;
    std::map<double, SettledFrequency> done;  // by frequency
    const Tube2Dof start_sys = make_tube_2dof(base);
    auto run_at = [&](double f) {
        if (done.count(f)) return true;
        // Warm start from the nearest frequency the sweep comes from (below it upward, above it
        // downward), else the base start: where the response has two stable branches, the
        // sweep stays on the one it is on until that ends, as a slow sweep on a shaker does.
        Trajectory<Tube2Dof> from = start_trajectory(start_sys, base.initial, 0.0, base.integration.initial_wall);
        if (o.downward) {
            if (const auto it = done.upper_bound(f); it != done.end()) from = it->second.end;
        } else if (const auto it = done.lower_bound(f); it != done.begin()) {
            from = std::prev(it)->second.end;
        }
        SettledFrequency s = settle_frequency(base, o, f, std::move(from));
        fr.steps += s.run.steps;
        fr.evaluations += s.evaluations;
        fr.status = s.run.status;
        const bool ok = s.run.status == StepStatus::ok;
        done.emplace(f, std::move(s));
        return ok;
    };
    // The curve so far, and eq. (22) on it.
    auto collect = [&] {
        fr.curve.clear();
        ResponseCurve c;
        for (const auto& [f, s] : done) {
            fr.curve.push_back(s.point);
            c.add(s.point.frequency_Hz, s.point.amplitude_m);
        }
        set_half_power(fr, half_power_of(c));
    };
    for (int k = 0; k < o.num; ++k) {
        const int i = o.downward ? o.num - 1 - k : k;
        const double f = o.num == 1 ? o.f_start_Hz : o.f_start_Hz + (o.f_stop_Hz - o.f_start_Hz) * i / (o.num - 1);
        if (!run_at(f)) return fr;
    }
    collect();
    for (int level = 0; level < o.refine_levels; ++level) {
        // Bisect the intervals that hold the peak and the two half-power crossings.
        std::vector<double> add;
        const auto& c = fr.curve;
        for (std::size_t i = 0; i + 1 < c.size(); ++i) {
            const double a = c[i].frequency_Hz, b = c[i + 1].frequency_Hz;
            auto holds = [&](double x) { return !std::isnan(x) && x >= a && x <= b; };
            const bool near_peak = holds(fr.resonant_frequency_Hz) ||
                                   std::abs(a - fr.resonant_frequency_Hz) < numerics::kSameFrequency_Hz ||
                                   std::abs(b - fr.resonant_frequency_Hz) < numerics::kSameFrequency_Hz;
            if (near_peak || holds(fr.half_power_low_Hz) || holds(fr.half_power_high_Hz)) add.push_back(0.5 * (a + b));
        }
        if (o.downward) std::reverse(add.begin(), add.end());
        for (double f : add)
            if (!run_at(f)) return fr;
        collect();
    }
    const bool all_steady = std::all_of(fr.curve.begin(), fr.curve.end(), [](const FrequencyPoint& p) { return p.steady; });
    if (!all_steady && fr.zeta_status == "ok") fr.zeta_status = "no steady state at some frequency";
    return fr;
}

}  // namespace hxtube
