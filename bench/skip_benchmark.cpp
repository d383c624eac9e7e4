#include "skip_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "hxtube/analyses/frequency_response.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "kernel_benchmark.hpp"
#include "shipped_configs.hpp"
#include "stopwatch.hpp"

namespace hxtube {

namespace {

// Both variants alternately, so that drifts of the machine hit them alike.
void time_both(SkipMeasurement& m, int repeats, const std::function<void()>& with, const std::function<void()>& without) {
    m.cpu_with_skip_s = m.cpu_without_skip_s = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        m.cpu_with_skip_s = std::min(m.cpu_with_skip_s, seconds(with));
        m.cpu_without_skip_s = std::min(m.cpu_without_skip_s, seconds(without));
    }
}

}  // namespace

std::vector<SkipMeasurement> benchmark_skips(int repeats, bool quick) {
    std::vector<SkipMeasurement> out;
    // Fixed steps, so that both sides of a skip take the same steps and differ only by it.
    RunSpec base = fixed_rk4(shipped_run("case1.json"));
    base.history_every = 1;
    if (quick) base.integration.duration_s = 0.005;
    {
        // A dry support against the same support solving its (zero-film) wall balance.
        RunSpec with = base;
        with.support.wet = false;
        RunSpec without = with;
        without.skips.dry_wall_balance = false;
        SkipMeasurement m{"no wall Newton without a film", "case1, dry_circular", 0, 0, 0, ""};
        m.effect = run_single(with).history->max_change(*run_single(without).history, "Fn");
        m.effect_measure = "max |change of Fn| over every step, N";
        with.keep_history = without.keep_history = false;
        time_both(m, repeats, [&] { run_single(with); }, [&] { run_single(without); });
        out.push_back(m);
    }
    {
        SkipMeasurement m{"no time history unless an output needs it", "case1", 0, 0, 0, ""};
        RunSpec with = base, without = base;
        with.keep_history = false;
        const RunResult a = run_single(with), b = run_single(without);
        m.effect = std::max(std::abs(a.metrics.max_normal_force_N - b.metrics.max_normal_force_N),
                            std::abs(a.metrics.wear_work_rate_W - b.metrics.wear_work_rate_W));
        m.effect_measure = "max |change| of peak Fn (N) and wear (W)";
        time_both(m, repeats, [&] { run_single(with); }, [&] { run_single(without); });
        out.push_back(m);
    }
    {
        // One Fig. 7 point: stop each frequency at its detected steady state, or always run the
        // cycle limit (steady_rtol = 0 never detects one).
        SkipMeasurement m{"frequency points stop at a detected steady state", "frequency response, 0.6 N, 80-88 Hz", 0, 0, 0, ""};
        RunSpec fr = shipped_run("fig7.json");
        fr.integration.dt_s = 4e-6;
        FrequencyResponseOptions with;
        with.f_start_Hz = 80;
        with.f_stop_Hz = 88;
        with.num = quick ? 5 : 9;
        with.refine_levels = 1;
        with.max_cycles = quick ? 100 : 300;
        FrequencyResponseOptions without = with;
        without.steady_rtol = 0.0;
        FrequencyResponse a, b;
        time_both(m, std::min(repeats, 2), [&] { a = frequency_response(fr, with); }, [&] { b = frequency_response(fr, without); });
        m.effect = std::max(std::abs(a.zeta - b.zeta) / b.zeta,
                            std::abs(a.resonant_frequency_Hz - b.resonant_frequency_Hz) / b.resonant_frequency_Hz);
        m.effect_measure = "max relative change of zeta and f_n";
        out.push_back(m);
    }
    return out;
}

}  // namespace hxtube
