// `hxtube bench kernel|fe|skips|work-precision|fluidelastic|random`: the benchmarks (bench/), timings not pass/fail.
#include <fmt/format.h>
#include <iostream>
#include <algorithm>
#include <cmath>
#include <memory>

#include "commands.hpp"
#include "config_reader.hpp"
#include "hxtube/tubes/fe_tube_model.hpp"
#include "fluidelastic_benchmark.hpp"
#include "kernel_benchmark.hpp"
#include "random_benchmark.hpp"
#include "run_config.hpp"
#include "shipped_configs.hpp"
#include "skip_benchmark.hpp"
#include "work_precision.hpp"

namespace hxtube {

namespace {

struct Args { std::string config; bool json = false; int repeats = 5; };

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// Kernel speed on Case 1 (or CONFIG).
void register_bench_kernel(CLI::App* bench) {
    auto args = std::make_shared<Args>();
    CLI::App* kernel = bench->add_subcommand("kernel", "ns per force evaluation and steps per second");
    kernel->add_option("config", args->config, "run configuration (default: the paper's Case 1)")
        ->check(CLI::ExistingFile);
    kernel->add_option("--repeats", args->repeats, "timings per measurement; the minimum is reported")
        ->check(CLI::Range(1, 1000));
    kernel->add_flag("--json", args->json, "print one JSON object");
    add_command(kernel, [args] {
        const RunSpec spec = args->config.empty() ? shipped_run("case1.json") : parse_run_config(read_json_file(args->config)).spec;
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

// Cost per step of the finite-element tube against its number of modes, beside the 2-DOF.
void register_bench_fe(CLI::App* bench) {
    auto fe = std::make_shared<Args>();
    fe->config = "configs/case3.json";
    CLI::App* fes = bench->add_subcommand("fe", "ns per step of the finite-element tube against the number of modes");
    fes->add_option("config", fe->config, "fe run configuration (default: configs/case3.json)")->check(CLI::ExistingFile);
    fes->add_option("--repeats", fe->repeats, "timings per measurement; the minimum is reported")->check(CLI::Range(1, 1000));
    fes->add_flag("--json", fe->json, "print one JSON object");
    add_command(fes, [fe] {
        RunSpec spec = fixed_rk4(parse_run_config(read_json_file(fe->config)).spec);
        if (!spec.tube.as<FeTubeModel>())
            throw ConfigError::at("/tube/model", "bench fe needs \"fe\"");
        const FeTubeSpec& fe_tube = spec.tube.as<FeTubeModel>()->spec;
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
        RunSpec two = fixed_rk4(shipped_run("case1.json"));
        two.integration = spec.integration;
        two.keep_history = false;
        const double ref = ns_per_step(two);
        nlohmann::json rows = nlohmann::json::array();
        const int kept = static_cast<int>(assemble(fe_tube.beam).kept.size());
        for (int m : {2, 4, 8, 14, 28, 56, 80}) {
            if (m > std::min(kept, kMaxModes)) continue;
            spec.tube.edit<FeTubeModel>().spec.modes = m;
            rows.push_back({{"modes", m}, {"ns_per_step", ns_per_step(spec)}});
        }
        if (fe->json) {
            std::cout << nlohmann::json{{"two_dof_ns_per_step", ref}, {"fe", rows}, {"supports", fe_tube.supports.size()}}.dump() << '\n';
            return 0;
        }
        fmt::print("2-DOF tube (Case 1 start, same step): {:8.1f} ns/step\n", ref);
        fmt::print("fe tube, {} loose support(s):\n  modes  ns/step  vs 2-DOF\n", fe_tube.supports.size());
        for (const auto& r : rows)
            fmt::print("  {:5}  {:7.1f}  {:6.2f}x\n", r["modes"].get<int>(), r["ns_per_step"].get<double>(),
                       r["ns_per_step"].get<double>() / ref);
        return 0;
    });
}

// Each skip's speed-up and its effect on the results.
void register_bench_skips(CLI::App* bench) {
    struct SkipArgs { bool json = false; int repeats = 5; bool quick = false; };
    auto sk = std::make_shared<SkipArgs>();
    CLI::App* sks = bench->add_subcommand("skips", "speed-up and effect of each piece of work a run leaves out");
    sks->add_option("--repeats", sk->repeats, "timings per variant; the minimum is reported")->check(CLI::Range(1, 1000));
    sks->add_flag("--json", sk->json, "print one JSON object");
    sks->add_flag("--quick", sk->quick, "shorter runs (a smoke run)");
    add_command(sks, [sk] {
        const std::vector<SkipMeasurement> ms = benchmark_skips(sk->repeats, sk->quick);
        if (sk->json) {
            nlohmann::json j = nlohmann::json::array();
            for (const SkipMeasurement& m : ms)
                j.push_back({{"skip", m.name}, {"case", m.case_name}, {"cpu_with_skip_s", m.cpu_with_skip_s},
                             {"cpu_without_skip_s", m.cpu_without_skip_s},
                             {"speedup", m.cpu_without_skip_s / m.cpu_with_skip_s}, {"effect", m.effect},
                             {"effect_measure", m.effect_measure}});
            std::cout << j.dump() << '\n';
            return 0;
        }
        for (const SkipMeasurement& m : ms)
            fmt::print("{}\n  on {}: {:.4g} s with, {:.4g} s without: {:.2f}x; effect {:.3g} ({})\n", m.name, m.case_name,
                       m.cpu_with_skip_s, m.cpu_without_skip_s, m.cpu_without_skip_s / m.cpu_with_skip_s, m.effect,
                       m.effect_measure);
        return 0;
    });
}

// Case 1, Case 2 and one stepped-sine point of Fig. 7 (0.6 N), each as the shipped config has it.
std::vector<WorkPrecisionCase> work_precision_cases(bool quick, int repeats) {
    FrequencyResponseOptions fo;
    fo.f_start_Hz = 80;
    fo.f_stop_Hz = 88;
    fo.num = quick ? 5 : 9;
    fo.refine_levels = 1;
    // The stepped sine's amplitudes settle to 1e-6 here (1e-3 by default), so that what is
    // compared is the integration, not where each run happened to call a frequency steady.
    fo.steady_rtol = 1e-6;
    WorkPrecisionGrid transient, frequency;
    transient.dts = quick ? std::vector<double>{8e-6, 4e-6} : std::vector<double>{8e-6, 4e-6, 2e-6, 1e-6, 5e-7, 2.5e-7, 1.25e-7};
    transient.rtols = quick ? std::vector<double>{1e-4, 1e-6} : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
    // The stepped sine is smooth: larger steps, and a reference at a looser tolerance (each
    // halving of rtol there costs seconds of CPU per response).
    frequency.dts = quick ? std::vector<double>{1.6e-5} : std::vector<double>{1.6e-5, 8e-6, 4e-6, 2e-6};
    frequency.rtols = quick ? std::vector<double>{1e-4} : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7};
    frequency.adaptive_max_step_s = 1e-4;
    frequency.reference_rtol = quick ? 1e-7 : 1e-9;
    return {work_precision_transient("case1", shipped_run("case1.json"), transient, repeats),
            work_precision_transient("case2", shipped_run("case2.json"), transient, repeats),
            work_precision_frequency("frequency_response_0.6N", shipped_run("fig7.json"), fo, frequency, repeats)};
}

// CPU time of each scheme at 1e-4 relative error in Case 1's peak normal force and wear work
// rate (null when its curve does not reach 1e-4 within the steps measured), the paper's
// scheme's time over the best one's, and every point.
nlohmann::json work_precision_json(const std::vector<WorkPrecisionCase>& cases) {
    std::string paper_scheme;
    nlohmann::json at = nlohmann::json::object();
    double paper = NAN, best = NAN, paper_wear = NAN, best_wear = NAN;
    for (const SchemeTraits& t : schemes()) {
        const std::string scheme = scheme_label(t);
        const double fn = cpu_at_error(cases[0], scheme, &WorkPrecisionPoint::peak_normal, 1e-4);
        const double wear = cpu_at_error(cases[0], scheme, &WorkPrecisionPoint::wear, 1e-4);
        at[scheme] = {{"peak_normal", num(fn)}, {"wear", num(wear)}};
        if (t.paper) { paper_scheme = scheme; paper = fn; paper_wear = wear; }
        if (std::isfinite(fn) && !(fn >= best)) best = fn;
        if (std::isfinite(wear) && !(wear >= best_wear)) best_wear = wear;
    }
    // When the paper's scheme does not reach 1e-4, its finest (slowest) point bounds the
    // speed-up from below, if that point is still above 1e-4.
    auto lower_bound = [&](double WorkPrecisionPoint::*error, double best_cpu) {
        double cpu = 0, err = 0;
        for (const WorkPrecisionPoint& p : cases[0].points)
            if (p.scheme == paper_scheme && p.cpu_s > cpu) { cpu = p.cpu_s; err = p.*error; }
        return err > 1e-4 ? cpu / best_cpu : NAN;
    };
    nlohmann::json out{{"speedup_at_1e-4", num(paper / best)}, {"speedup_at_1e-4_wear", num(paper_wear / best_wear)},
                       {"speedup_at_1e-4_lower_bound", num(std::isnan(paper) ? lower_bound(&WorkPrecisionPoint::peak_normal, best) : NAN)},
                       {"speedup_at_1e-4_wear_lower_bound",
                        num(std::isnan(paper_wear) ? lower_bound(&WorkPrecisionPoint::wear, best_wear) : NAN)},
                       {"cpu_s_at_1e-4", at}, {"cases", nlohmann::json::array()}};
    for (const WorkPrecisionCase& c : cases) {
        nlohmann::json cj{{"name", c.name}, {"reference_scheme", c.reference_scheme},
                          {"reference_dt_s", c.reference_dt_s}, {"reference_rtol", c.reference_rtol},
                          {"reference_self_change", num(c.reference_self_change)}, {"points", nlohmann::json::array()}};
        for (const WorkPrecisionPoint& p : c.points)
            cj["points"].push_back({{"scheme", p.scheme}, {"dt_s", p.dt_s}, {"rtol", num(p.rtol)}, {"cpu_s", p.cpu_s},
                                    {"force_evaluations", p.force_evaluations},
                                    {"newton_per_evaluation", p.newton_per_evaluation},
                                    {"peak_normal", num(p.peak_normal)}, {"peak_tangential", num(p.peak_tangential)},
                                    {"wear", num(p.wear)}, {"trajectory_l2", num(p.trajectory_l2)},
                                    {"entry_time_s", num(p.entry_time_s)}, {"exit_time_s", num(p.exit_time_s)},
                                    {"zeta", num(p.zeta)}, {"resonance", num(p.resonance)}});
        out["cases"].push_back(cj);
    }
    return out;
}

void print_work_precision(const std::vector<WorkPrecisionCase>& cases, const nlohmann::json& out) {
    for (const WorkPrecisionCase& c : cases) {
        fmt::print("{}: reference {} at rtol {:.3g} (largest step {:.3g} s), which itself moves by {:.2g} "
                   "when rtol is halved\n", c.name, c.reference_scheme, c.reference_rtol, c.reference_dt_s,
                   c.reference_self_change);
        const bool freq = c.name.rfind("frequency", 0) == 0;
        if (freq) fmt::print("  {:<20} {:>9} {:>7} {:>10} {:>10} {:>10}\n", "scheme", "dt_s", "rtol", "cpu_s", "zeta", "f_n");
        else fmt::print("  {:<20} {:>9} {:>7} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "scheme", "dt_s", "rtol",
                        "cpu_s", "peak Fn", "peak Ft", "wear", "traj L2", "entry s", "newton/ev");
        for (const WorkPrecisionPoint& p : c.points) {
            const std::string rtol = std::isnan(p.rtol) ? "" : fmt::format("{:.0e}", p.rtol);
            if (freq) fmt::print("  {:<20} {:9.3g} {:>7} {:10.4g} {:10.2e} {:10.2e}\n", p.scheme, p.dt_s, rtol, p.cpu_s,
                                 p.zeta, p.resonance);
            else fmt::print("  {:<20} {:9.3g} {:>7} {:10.4g} {:10.2e} {:10.2e} {:10.2e} {:10.2e} {:10.2e} {:10.2f}\n",
                            p.scheme, p.dt_s, rtol, p.cpu_s, p.peak_normal, p.peak_tangential, p.wear, p.trajectory_l2,
                            p.entry_time_s, p.newton_per_evaluation);
        }
    }
    for (const auto& [scheme, v] : out["cpu_s_at_1e-4"].items())
        fmt::print("{:<20} CPU at 1e-4 in Case 1: peak Fn {} s, wear {} s\n", scheme, v["peak_normal"].dump(), v["wear"].dump());
    fmt::print("speedup_at_1e-4 (Case 1, paper scheme / best): peak Fn {}, wear {}; lower bounds where the paper's "
               "scheme does not reach 1e-4: {}, {}\n", out["speedup_at_1e-4"].dump(), out["speedup_at_1e-4_wear"].dump(),
               out["speedup_at_1e-4_lower_bound"].dump(), out["speedup_at_1e-4_wear_lower_bound"].dump());
}

// Work against precision for every scheme on Case 1, Case 2 and one frequency point.
void register_bench_work_precision(CLI::App* bench) {
    struct WpArgs { bool json = false; int repeats = 5; bool quick = false; };
    auto wp = std::make_shared<WpArgs>();
    CLI::App* wps = bench->add_subcommand("work-precision", "error against CPU time for each scheme and step");
    wps->add_option("--repeats", wp->repeats, "timings per point; the minimum is reported")->check(CLI::Range(1, 1000));
    wps->add_flag("--json", wp->json, "print one JSON object");
    wps->add_flag("--quick", wp->quick, "fewer steps and a narrower frequency band (a smoke run)");
    add_command(wps, [wp] {
        const std::vector<WorkPrecisionCase> cases = work_precision_cases(wp->quick, wp->repeats);
        const nlohmann::json out = work_precision_json(cases);
        if (wp->json) std::cout << out.dump() << '\n';
        else print_work_precision(cases, out);
        return 0;
    });
}

// The fluidelastic stability screen's cost, and the fluidelastic load's in a time run.
void register_bench_fluidelastic(CLI::App* bench) {
    auto args = std::make_shared<Args>();
    args->repeats = 3;
    CLI::App* fl = bench->add_subcommand("fluidelastic", "stability screen of 20 modes at 100 velocities; a time run with "
                                                         "and without the fluidelastic load");
    fl->add_option("--repeats", args->repeats, "timings per measurement; the minimum is reported")->check(CLI::Range(1, 1000));
    fl->add_flag("--json", args->json, "print one JSON object");
    add_command(fl, [args] {
        const nlohmann::json out = fluidelastic_benchmark(args->repeats);
        if (args->json) {
            std::cout << out.dump() << '\n';
            return 0;
        }
        const nlohmann::json& s = out["stability"];
        fmt::print("stability screen: {} modes at {} velocities in {:.3f} s\n", s["modes"].get<int>(), s["velocities"].get<int>(),
                   s["seconds"].get<double>());
        for (const auto& r : out["time_domain"])
            fmt::print("{}: {:.3f} s with the fluidelastic load, {:.3f} s without: {:.3f}x\n", r["case"].get<std::string>(),
                       r["seconds_with"].get<double>(), r["seconds_without"].get<double>(), r["ratio"].get<double>());
        return 0;
    });
}

// Random responses: simulated seconds per CPU second and the wear work rate's error.
void register_bench_random(CLI::App* bench) {
    auto args = std::make_shared<Args>();
    auto quick = std::make_shared<bool>(false);
    CLI::App* rb = bench->add_subcommand("random", "random responses: simulated s per CPU s and wear error (2-DOF, fe), "
                                                   "and the built-in Fig. 7 sweep's wall time");
    rb->add_flag("--quick", *quick, "shorter runs against a looser reference (a smoke run)");
    rb->add_flag("--json", args->json, "print one JSON object");
    add_command(rb, [args, quick] {
        const nlohmann::json out = random_benchmark(*quick);
        if (args->json) {
            std::cout << out.dump() << '\n';
            return 0;
        }
        for (const auto& c : out["cases"])
            fmt::print("{}: {:.1f} simulated s in {:.2f} CPU s = {:.1f} per CPU s, {} steps ({:.2f} us each, {:.1f} "
                       "force evaluations of {:.0f} ns; {:.3f} rejected trials a step, {:.0f} switches a simulated s), "
                       "wear work rate error {:.2g} against rtol {:g}\n",
                       c["case"].get<std::string>(), c["simulated_s"].get<double>(), c["cpu_s"].get<double>(),
                       c["simulated_s_per_cpu_s"].get<double>(), c["steps"].get<long>(), c["us_per_step"].get<double>(),
                       c["evaluations_per_step"].get<double>(), c["ns_per_evaluation"].get<double>(),
                       c["rejected_per_step"].get<double>(), c["events_per_simulated_s"].get<double>(),
                       c["relative_error"].get<double>(), c["reference_rtol"].get<double>());
        const auto& f = out["fig7"];
        fmt::print("built-in Fig. 7 sweep: {} points on {} threads in {:.2f} s\n", f["points"].get<long>(),
                   f["threads"].get<int>(), f["wall_s"].get<double>());
        return 0;
    });
}

}  // namespace

void register_bench(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks (timings, not pass/fail)");
    bench->require_subcommand(1);
    register_bench_kernel(bench);
    register_bench_fe(bench);
    register_bench_skips(bench);
    register_bench_work_precision(bench);
    register_bench_fluidelastic(bench);
    register_bench_random(bench);
}

}  // namespace hxtube
