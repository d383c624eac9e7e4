#include "kernel_benchmark.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "hxtube/time/rk4.hpp"
#include "stopwatch.hpp"

namespace hxtube {

RunSpec fixed_rk4(RunSpec spec) {
    if (traits(spec.integration.scheme).adaptive) {
        spec.integration.scheme = Scheme::rk4_added_mass;
        spec.integration.dt_s = traits(Scheme::rk4_added_mass).default_dt_s;
    }
    return spec;
}

KernelTiming benchmark_kernel(RunSpec spec, int repeats) {
    spec = fixed_rk4(spec);
    spec.keep_history = false;
    KernelTiming out;
    out.repeats = repeats;
    const Tube2Dof sys = make_tube_2dof(spec);

    // States met along the run, with their memories, to time evaluations on a realistic mix.
    struct Point { double t; Tube2Dof::State x; Tube2Dof::Memory mem; };
    std::vector<Point> points;
    const auto total = static_cast<std::int64_t>(spec.integration.duration_s / spec.integration.dt_s);
    const std::int64_t every = std::max<std::int64_t>(1, total / 2000);
    std::int64_t k = 0;
    Tube2Dof::Memory last{};
    auto record = [&](const auto& s) {
        if (k++ % every == 0) points.push_back({s.t, s.x, last});
        last = Tube2Dof::commit(s.ev);
    };
    integrate_const(sys, Rk4<Tube2Dof>{}, spec.initial, 0.0, spec.integration.duration_s,
                    spec.integration.dt_s, record);

    const double h = 0.5 * spec.integration.dt_s;
    const int inner = 20;
    double best_eval = std::numeric_limits<double>::infinity();
    volatile double sink = 0;  // keeps the evaluations from being optimised away
    double iterations = 0;
    for (int r = 0; r < repeats; ++r) {
        iterations = 0;
        const double s = seconds([&] {
            for (int i = 0; i < inner; ++i)
                for (const Point& p : points) {
                    const auto ev = sys.evaluate(p.t, p.x, p.mem, h);
                    sink = sink + ev.dxdt[2];
                    iterations += ev.support.newton_iterations;
                }
        });
        best_eval = std::min(best_eval, s / (inner * static_cast<double>(points.size())));
    }
    out.ns_per_force_evaluation = best_eval * 1e9;
    out.mean_newton_iterations = iterations / (inner * static_cast<double>(points.size()));

    double best_run = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        const RunResult res = run_single(spec);
        best_run = std::min(best_run, res.wall_time_s);
        out.steps = res.integration.steps;
    }
    out.steps_per_second = static_cast<double>(out.steps) / best_run;
    out.ns_per_step = best_run / static_cast<double>(out.steps) * 1e9;
    return out;
}

}  // namespace hxtube
