// `hxtube sweep [CONFIG] [--out FILE.h5] [--resume]`: a parametric sweep on all threads and,
// under mpirun, all ranks. Without CONFIG it runs the built-in default (configs/fig7.json).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <mpi.h>

#include "commands.hpp"
#include "config_reader.hpp"
#include "run/config_document.hpp"
#include "run/stop_signals.hpp"
#include "run/sweep_job.hpp"
#include "shipped_configs.hpp"

namespace hxtube {

namespace {
struct SweepArgs {
    std::string config, out, slice;
    std::vector<std::string> merges, sets;
    double max_steps = kDefaultMaxPlannedSteps;
    SweepOptions opt;
};

// "K/N" into the options' slice; anything else is bad input naming --slice.
void parse_slice(const std::string& text, SweepOptions& o) {
    long long k = -1, n = 0;
    char slash = 0, rest = 0;
    if (std::sscanf(text.c_str(), "%lld %c %lld %c", &k, &slash, &n, &rest) != 3 || slash != '/' || n < 1 || k < 0 || k >= n)
        throw ConfigError("--slice", fmt::format("error: --slice expects K/N with 0 <= K < N, got \"{}\"", text));
    o.slice_index = k;
    o.slice_count = n;
}

// The sweep config, with each fragment merged into its base, then the overrides applied.
SweepPlan load_plan(const SweepArgs& a) {
    const std::string dir = config_dir(a.config);
    const nlohmann::json doc = a.config.empty() ? shipped_config("fig7.json") : read_json_file(a.config);
    return parse_sweep_config(prepared_config(doc, dir, a.merges, a.sets), dir, a.max_steps);
}

// What the sweep did, on rank 0, and its exit code: 1 if a point failed numerically (the table
// is written whole either way), 128 + the signal if one stopped it.
int report(const SweepJob& job, const SweepOptions& opt) {
    const SweepSummary& s = job.summary;
    if (job.was_complete) {
        if (s.is_root) fmt::print("{}: complete already ({} points, {} failed); nothing to do\n", opt.out, s.done, s.failed);
        return s.failed == 0 ? 0 : 1;
    }
    if (s.interrupted) {
        const int sig = StopOnSignals::received();
        if (s.is_root)
            std::cerr << fmt::format("hxtube sweep: interrupted by {}: {} of {} points are in {} ({} failed); the same "
                                     "command with --resume computes the other {}\n",
                                     StopOnSignals::name(sig), s.done, s.total, opt.out, s.failed, s.total - s.done);
        return 128 + (sig != 0 ? sig : SIGINT);
    }
    if (s.is_root && !opt.quiet)
        fmt::print("{}: {} points ({} computed now, {} failed) on {} rank(s) x {} thread(s) in {:.2f} s\n", opt.out, s.done,
                   s.computed, s.failed, s.ranks, s.threads_per_rank, s.wall_time_s);
    if (s.is_root && s.failed > 0)
        std::cerr << fmt::format("hxtube sweep: {} of {} points failed (status \"failed\" and the reason in {})\n", s.failed,
                                 s.done, opt.out);
    return s.failed > 0 ? 1 : 0;
}

}  // namespace

void register_sweep(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    CLI::App* sub = app.add_subcommand("sweep", "Run a parametric sweep into an HDF5 results table");
    sub->add_option("config", a->config, "sweep configuration (JSON; default: the built-in Fig. 7 sweep)")
        ->check(CLI::ExistingFile);
    CLI::Option* out = sub->add_option("-o,--out", a->out, "results file (default: CONFIG stem + .h5, or fig7.h5)");
    sub->add_option("--merge", a->merges, "merge a config fragment into the base (e.g. from fit-fmod --write-config)")
        ->check(CLI::ExistingFile);
    sub->add_option("--set", a->sets,
                    "override a key of the sweep config: /json/pointer=value, e.g. /base/support/clearance_m=2e-4 "
                    "(repeatable, after --merge)");
    add_max_steps(sub, a->max_steps);
    sub->add_flag("--resume", a->opt.resume, "finish an interrupted sweep: compute only the missing points");
    sub->add_flag("--force", a->opt.force, "overwrite an existing results file");
    sub->add_flag("-q,--quiet", a->opt.quiet, "no progress on stderr");
    sub->add_option("--threads", a->opt.threads, "threads per rank (default: OpenMP's, OMP_NUM_THREADS)")
        ->check(CLI::Range(1, 4096));
    sub->add_option("--snapshot-interval", a->opt.snapshot_interval_s,
                    "seconds between rewrites of the results file (the journal is written per point)")
        ->check(CLI::Range(0.0, 1e6));
    sub->add_option("--slice", a->slice,
                    "compute only slice K of N (0 <= K < N): the points whose id % N == K, for array jobs; "
                    "`hxtube merge` joins the slices' files");
    add_command(sub, [a, out] {
        MpiSession mpi;
        const StopOnSignals stop_on_signals;
        try {
            if (!a->slice.empty()) parse_slice(a->slice, a->opt);
            const SweepPlan plan = load_plan(*a);
            a->opt.out = out->count() > 0 ? a->out
                         : a->config.empty() ? std::string("fig7.h5")
                                             : std::filesystem::path(a->config).stem().string() + ".h5";
            return report(run_sweep_job(plan, a->opt, mpi), a->opt);
        } catch (const ConfigError& e) {
            if (mpi.rank() == 0) std::cerr << e.what() << '\n';
            if (mpi.active() && mpi.size() > 1) MPI_Abort(MPI_COMM_WORLD, 2);
            return 2;
        } catch (const std::exception& e) {
            std::cerr << "hxtube sweep: " << e.what() << '\n';
            if (mpi.active() && mpi.size() > 1) MPI_Abort(MPI_COMM_WORLD, 1);
            return 1;
        }
    });
}

}  // namespace hxtube
