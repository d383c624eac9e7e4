#include "run/sweep_job.hpp"

#include <filesystem>
#include <mpi.h>
#include <fmt/format.h>
#include <optional>

#include "config_reader.hpp"
#include "output_lock.hpp"
#include "storage/results_file.hpp"

namespace hxtube {

namespace {

// What the output holds decides whether the sweep may start, resume or has nothing to do; it
// never writes onto another sweep's results unless forced.
enum class Output { start, resume, complete };

Output check_output(const SweepOptions& o, const SweepPlan& plan) {
    const bool journal = std::filesystem::exists(o.out + ".journal"), file = std::filesystem::exists(o.out);
    if (o.force) return Output::start;
    if (!o.resume) {
        if (journal)
            throw ConfigError("--out", fmt::format("error: {} is an interrupted sweep; use --resume to finish it or --force "
                                                   "to start over", o.out));
        if (file) throw ConfigError("--out", fmt::format("error: {} exists; use --force to overwrite it", o.out));
        return Output::start;
    }
    if (file) {
        std::string fingerprint;
        try {
            fingerprint = read_root_attribute(o.out, "fingerprint");
        } catch (const std::exception&) {
            // not an hxtube results file, or one from before fingerprints
        }
        std::string slice;
        try {
            slice = read_root_attribute(o.out, "slice_index") + "/" + read_root_attribute(o.out, "slice_count");
        } catch (const std::exception&) {
            // a results file from before slices
        }
        if (fingerprint != plan.config_hash || slice != fmt::format("{}/{}", o.slice_index, o.slice_count))
            throw ConfigError("--out", fmt::format("error: {} holds the results of another sweep or slice (or is no results "
                                                   "file); use another --out, or --force to overwrite it", o.out));
        if (!journal && read_root_attribute(o.out, "complete") == "1") return Output::complete;
    }
    return Output::resume;
}

}  // namespace

SweepJob run_sweep_job(const SweepPlan& plan, const SweepOptions& opt, const MpiSession& mpi) {
    check_writable_output(opt.out, "--out");
    // Rank 0 alone looks at the output, under its lock, and tells the others: a rank that looked
    // later would find the journal rank 0 has begun and refuse to start.
    std::optional<OutputLock> lock;
    int state = 0;
    if (mpi.rank() == 0) {
        lock.emplace(opt.out, "--out");
        state = static_cast<int>(check_output(opt, plan));
    }
    if (mpi.active() && mpi.size() > 1) MPI_Bcast(&state, 1, MPI_INT, 0, MPI_COMM_WORLD);
    SweepJob job;
    if (static_cast<Output>(state) == Output::complete) {
        job.was_complete = true;
        job.summary.total = opt.slice_size(static_cast<std::int64_t>(plan.points.size()));
        job.summary.done = std::stoll(read_root_attribute(opt.out, "points_done"));
        job.summary.failed = std::stoll(read_root_attribute(opt.out, "points_failed"));
        job.summary.is_root = mpi.rank() == 0;
        return job;
    }
    job.summary = run_sweep(plan, opt, mpi);
    return job;
}

}  // namespace hxtube
