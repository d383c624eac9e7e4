// `hxtube run CONFIG`: one tube and its supports; a run file and a summary.
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "run/config_document.hpp"
#include "run/run_job.hpp"
#include "run/sweep_config.hpp"
#include "run_config.hpp"

namespace hxtube {

namespace {
struct RunArgs {
    std::string config, out;
    std::vector<std::string> sets, merges;
    bool json = false, force = false;
    double max_steps = kDefaultMaxPlannedSteps;
};

void print_human(const nlohmann::json& s, const std::string& out) {
    auto num = [&](const char* k) { return s[k].is_null() ? std::string("n/a") : fmt::format("{:.4g}", s[k].get<double>()); };
    fmt::print("status                       {}\n", s["status"].get<std::string>());
    if (s.contains("failure")) fmt::print("failure                      {}\n", s["failure"].get<std::string>());
    fmt::print("peak normal force            {} N\n", num("max_normal_force_N"));
    fmt::print("peak tangential force        {} N\n", num("max_tangential_force_N"));
    fmt::print("normal force at roughness    {} N\n", num("normal_force_at_roughness_entry_N"));
    fmt::print("contacts                     {}\n", s["contact_count"].get<long>());
    fmt::print("sliding reversals            {}\n", s["sliding_reversal_count"].get<long>());
    fmt::print("contact time fraction        {}\n", num("contact_time_fraction"));
    fmt::print("wear work rate               {} W\n", num("wear_work_rate_W"));
    if (s.contains("supports") && s["supports"].size() > 1) {
        fmt::print("per support (the lines above are support 0's):\n{:>8} {:>14} {:>9} {:>14} {:>14}\n", "support", "peak Fn (N)",
                   "contacts", "contact frac.", "wear (W)");
        for (std::size_t i = 0; i < s["supports"].size(); ++i) {
            const nlohmann::json& m = s["supports"][i];
            fmt::print("{:>8} {:>14.4g} {:>9} {:>14.4g} {:>14.4g}\n", i, m["max_normal_force_N"].get<double>(),
                       m["contact_count"].get<long>(), m["contact_time_fraction"].get<double>(),
                       m["wear_work_rate_W"].get<double>());
        }
    }
    fmt::print("steps                        {} in {} s\n", s["steps"].get<long>(), num("wall_time_s"));
    fmt::print("written                      {}\n", out);
}
}  // namespace

void register_run(CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* sub = app.add_subcommand("run", "Run one tube and write its time history (HDF5)");
    sub->add_option("config", args->config, "run configuration (JSON)")->required()->check(CLI::ExistingFile);
    CLI::Option* out_option = sub->add_option("-o,--out", args->out, "output file (default: CONFIG stem + .h5)");
    sub->add_flag("--json", args->json, "print the summary as one JSON object");
    sub->add_flag("--force", args->force, "overwrite an existing output file");
    sub->add_option("--merge", args->merges, "merge a config fragment file (e.g. from fit-fmod --write-config)")
        ->check(CLI::ExistingFile);
    sub->add_option("--set", args->sets, "override a key: /json/pointer=value (repeatable, after --merge)");
    add_max_steps(sub, args->max_steps);
    add_command(sub, [args, out_option] {
        const nlohmann::json doc =
            prepared_config(read_json_file(args->config), config_dir(args->config), args->merges, args->sets);
        const std::string out =
            out_option->count() == 0 ? std::filesystem::path(args->config).stem().string() + ".h5" : args->out;
        const nlohmann::json s = run_job(doc, out, args->max_steps, args->force);
        for (const auto& w : s.value("warnings", nlohmann::json::array())) fmt::print(stderr, "warning: {}\n", w.get<std::string>());
        if (args->json) std::cout << s.dump() << '\n';
        else print_human(s, out);
        return s["status"] == "ok" ? 0 : 1;
    });
}

void register_validate(CLI::App& app) {
    struct Args {
        std::string config;
        std::vector<std::string> sets, merges;
        double max_steps = kDefaultMaxPlannedSteps;
    };
    auto a = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("validate", "Check a configuration without running it");
    sub->add_option("config", a->config, "run or sweep configuration (JSON)")->required()->check(CLI::ExistingFile);
    sub->add_option("--merge", a->merges, "merge a config fragment file into the run config (a sweep's base), as run and sweep do")
        ->check(CLI::ExistingFile);
    sub->add_option("--set", a->sets, "override a key: /json/pointer=value (repeatable, after --merge), as run and sweep do");
    add_max_steps(sub, a->max_steps);
    add_command(sub, [a] {
        const std::string dir = config_dir(a->config);
        const nlohmann::json doc = prepared_config(read_json_file(a->config), dir, a->merges, a->sets);
        // A sweep config's every point is validated.
        if (!is_sweep_config(doc)) {
            const RunConfig cfg = parse_run_config(doc);
            const double steps = check_run_work(cfg.spec, a->max_steps);
            fmt::print("{}: valid run config, {:.3g} planned steps{}\n", a->config, steps,
                       traits(cfg.spec.integration.scheme).adaptive ? " (at least: adaptive)" : "");
            return 0;
        }
        const SweepPlan plan = parse_sweep_config(doc, dir, a->max_steps);
        std::string names;
        for (const std::string& n : plan.analysis_names()) names += (names.empty() ? "" : ", ") + n;
        fmt::print("{}: valid sweep config, {} points ({}), analyses: {}, {:.3g} planned steps\n", a->config,
                   plan.points.size(),
                   plan.params.empty() ? std::string("no swept parameters") : fmt::format("{} swept parameters", plan.params.size()),
                   names, plan.planned_steps);
        return 0;
    });
}

}  // namespace hxtube
