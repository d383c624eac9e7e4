// `hxtube bench kernel [CONFIG] [--json]`: kernel speed on Case 1 (or CONFIG).
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hxtube/kernel_benchmark.hpp"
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
}

}  // namespace hxtube
