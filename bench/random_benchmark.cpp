#include "random_benchmark.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "hxtube/analyses/random_response.hpp"
#include "run/sweep_config.hpp"
#include "run/sweep_job.hpp"
#include "shipped_configs.hpp"

namespace hxtube {

namespace {

// CPU seconds of this thread: the benchmarks run one point on one thread.
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A sweep point as the sweep runs it (its random forces seeded for the point), by its parameters.
RunSpec point_of(const std::string& config, const std::vector<double>& params) {
    const SweepPlan plan = parse_sweep_config(shipped_config(config), ".");
    for (const SweepPoint& p : plan.points)
        if (p.params == params) return p.spec;
    throw std::logic_error("bench random: no such point in " + config);
}

nlohmann::json one_case(const std::string& name, const RunSpec& spec, double duration_s, double transient_s,
                        double reference_rtol) {
    RandomResponseOptions o;
    o.transient_s = transient_s;
    o.batch_s = 0.5;
    o.max_duration_s = duration_s;
    o.target_rel_ci95 = 1e-12;  // never reached: the whole duration, as a long study's point runs
    const double t0 = cpu_seconds();
    const RandomResponse r = random_response(spec, o);
    const double cpu = cpu_seconds() - t0;
    RunSpec fine = spec;
    fine.integration.scheme = Scheme::dopri5_events;
    // One reference whatever the config's settings, so that a change of them is measured.
    fine.integration.rtol = reference_rtol;
    fine.integration.event_time_tol_s = IntegrationParams{}.event_time_tol_s;
    const RandomResponse ref = random_response(fine, o);
    const double w = r.stats.wear_work_rate_W.mean, w_ref = ref.stats.wear_work_rate_W.mean;
    return {{"case", name},
            {"simulated_s", r.simulated_s},
            {"cpu_s", cpu},
            {"simulated_s_per_cpu_s", r.simulated_s / cpu},
            {"steps", r.steps},
            {"us_per_step", 1e6 * cpu / static_cast<double>(r.steps)},
            {"evaluations_per_step", static_cast<double>(r.evaluations) / static_cast<double>(r.steps)},
            {"ns_per_evaluation", 1e9 * cpu / static_cast<double>(r.evaluations)},
            {"rejected_per_step", static_cast<double>(r.rejected) / static_cast<double>(r.steps)},
            {"events_per_simulated_s", static_cast<double>(r.events) / r.simulated_s},
            {"wear_work_rate_W", w},
            {"reference_W", w_ref},
            {"reference_rtol", fine.integration.rtol},
            {"relative_error", std::abs(w - w_ref) / std::abs(w_ref)}};
}

}  // namespace

nlohmann::json random_benchmark(bool quick) {
    const double reference_rtol = quick ? 1e-8 : 1e-9;
    nlohmann::json cases = nlohmann::json::array();
    cases.push_back(one_case("2-DOF, configs/turbulence_wear.json at flow level 4, 100 um",
                             point_of("turbulence_wear.json", {4.0, 1e-4}), quick ? 10.0 : 40.0, 0.5, reference_rtol));
    cases.push_back(one_case("fe, 3 supports, configs/multispan_turbulence.json at 100 um",
                             point_of("multispan_turbulence.json", {1e-4}), quick ? 2.0 : 10.5, 0.5, reference_rtol));
    // The built-in sweep as the main job runs it.
    const SweepPlan fig7 = parse_sweep_config(shipped_config("fig7.json"), ".");
    const std::string out = (std::filesystem::temp_directory_path() / "hxtube_bench_fig7.h5").string();
    SweepOptions opt;
    opt.out = out;
    opt.force = true;
    opt.quiet = true;
    const MpiSession alone(false);
    const auto t0 = std::chrono::steady_clock::now();
    const SweepJob job = run_sweep_job(fig7, opt, alone);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::remove(out);
    return {{"cases", cases},
            {"fig7", {{"points", job.summary.done}, {"threads", omp_get_max_threads()}, {"wall_s", wall}}}};
}

}  // namespace hxtube
