// `hxtube bench kernel [CONFIG] [--json]`: kernel speed on Case 1 (or CONFIG).
#include <fmt/format.h>
#include <iostream>
#include <algorithm>
#include <memory>

#include "commands.hpp"
#include "hxtube/kernel_benchmark.hpp"
#include "config_reader.hpp"
#include "run_config.hpp"

namespace hxtube {

void register_bench(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks (timings, not pass/fail)");
    bench->require_subcommand(1);
    struct Args { std::string config; bool json = false; int repeats = 5; };
    auto args = std::make_shared<Args>();
    CLI::App* kernel = bench->add_subcommand("kernel", "ns per force evaluation and steps per second");
    kernel->add_option("config", args->config, "run configuration (default: the paper's Case 1)")
        ->check(CLI::ExistingFile);
    kernel->add_option("--repeats", args->repeats, "timings per measurement; the minimum is reported")
        ->check(CLI::Range(1, 1000));
    kernel->add_flag("--json", args->json, "print one JSON object");
    add_command(kernel, [args] {
        RunSpec spec;
        if (args->config.empty()) {
            spec.initial << 0.17e-3, 0.0, 0.0, 0.34;
            spec.integration.duration_s = 0.02;
        } else {
            spec = parse_run_config(read_json_file(args->config)).spec;
        }
        const KernelTiming k = benchmark_kernel(spec, args->repeats);
        if (args->json) {
            nlohmann::json j{{"ns_per_force_evaluation", k.ns_per_force_evaluation},
                             {"mean_newton_iterations", k.mean_newton_iterations},
                             {"steps_per_second", k.steps_per_second}, {"ns_per_step", k.ns_per_step},
                             {"steps", k.steps}, {"repeats", k.repeats}};
            std::cout << j.dump() << '\n';
        } else {
            fmt::print("force evaluation  {:8.1f} ns  ({:.2f} Newton iterations on average)\n",
                       k.ns_per_force_evaluation, k.mean_newton_iterations);
            fmt::print("RK4 step          {:8.1f} ns  ({:.3g} steps/s, {} steps, min of {})\n", k.ns_per_step,
                       k.steps_per_second, k.steps, k.repeats);
        }
        return 0;
    });

    // Cost per step of the finite-element tube against its number of modes, beside the 2-DOF.
    auto fe = std::make_shared<Args>();
    fe->config = "configs/case3.json";
    CLI::App* fes = bench->add_subcommand("fe", "ns per step of the finite-element tube against the number of modes");
    fes->add_option("config", fe->config, "fe run configuration (default: configs/case3.json)")->check(CLI::ExistingFile);
    fes->add_option("--repeats", fe->repeats, "timings per measurement; the minimum is reported")->check(CLI::Range(1, 1000));
    fes->add_flag("--json", fe->json, "print one JSON object");
    add_command(fes, [fe] {
        RunSpec spec = parse_run_config(read_json_file(fe->config)).spec;
        if (!spec.fe) throw ConfigError("/tube/model", "config error at /tube/model: bench fe needs \"fe\"");
        spec.keep_history = false;
        // Long enough that building the modes (an 80-DOF eigensolve) does not count.
        spec.integration.duration_s = std::max(spec.integration.duration_s, 0.04);
        auto ns_per_step = [&](const RunSpec& s) {
            double best = 1e300;
            std::int64_t steps = 1;
            for (int r = 0; r < fe->repeats; ++r) {
                const RunResult res = run_single(s);
                best = std::min(best, res.wall_time_s);
                steps = std::max<std::int64_t>(1, res.integration.steps);
            }
            return best / static_cast<double>(steps) * 1e9;
        };
        RunSpec two;
        two.initial << 0.17e-3, 0.0, 0.0, 0.34;
        two.integration = spec.integration;
        two.keep_history = false;
        const double ref = ns_per_step(two);
        nlohmann::json rows = nlohmann::json::array();
        const int kept = static_cast<int>(assemble(spec.fe->beam).kept.size());
        for (int m : {2, 4, 8, 14, 28, 56, 80}) {
            if (m > std::min(kept, kMaxModes)) continue;
            spec.fe->modes = m;
            rows.push_back({{"modes", m}, {"ns_per_step", ns_per_step(spec)}});
        }
        if (fe->json) {
            std::cout << nlohmann::json{{"two_dof_ns_per_step", ref}, {"fe", rows}, {"supports", spec.fe->supports.size()}}.dump() << '\n';
            return 0;
        }
        fmt::print("2-DOF tube (Case 1 start, same step): {:8.1f} ns/step\n", ref);
        fmt::print("fe tube, {} loose support(s):\n  modes  ns/step  vs 2-DOF\n", spec.fe->supports.size());
        for (const auto& r : rows)
            fmt::print("  {:5}  {:7.1f}  {:6.2f}x\n", r["modes"].get<int>(), r["ns_per_step"].get<double>(),
                       r["ns_per_step"].get<double>() / ref);
        return 0;
    });
}

}  // namespace hxtube
