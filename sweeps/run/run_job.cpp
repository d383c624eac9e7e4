#include "run/run_job.hpp"

#include <filesystem>
#include <fmt/format.h>

#include "config_reader.hpp"
#include "hxtube/analyses/fluidelastic_stability.hpp"
#include "run/sweep_config.hpp"
#include "run_output.hpp"

namespace hxtube {

double check_run_work(const RunSpec& spec, double max_steps) {
    const double steps = planned_steps(spec.integration);
    check_planned_steps(steps, max_steps, "/integration/duration_s", "the run");
    check_history_size(spec);
    return steps;
}

nlohmann::json run_job(const nlohmann::json& doc, const std::string& out, double max_steps, bool force) {
    const RunConfig cfg = parse_run_config(doc);
    check_run_work(cfg.spec, max_steps);
    check_writable_output(out, "--out");
    // The rule of `hxtube sweep`: an existing file is replaced only when asked.
    if (!force && std::filesystem::exists(out))
        throw ConfigError("--out", fmt::format("error: {} exists; use --force to overwrite it", out));
    const RunResult r = run_single(cfg.spec);
    write_run_file(out, cfg, r);
    nlohmann::json summary = run_summary(r, cfg.spec);
    if (const std::string w = fluidelastic_table_warning(cfg.spec); !w.empty()) summary["warnings"] = {w};
    return summary;
}

}  // namespace hxtube
