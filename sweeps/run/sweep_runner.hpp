// Runs a sweep plan on this process's OpenMP threads and, under mpirun, on all ranks: points
// are handed out one at a time by rank 0 (dynamic balance), rank 0 journals every finished
// point at once and rewrites the results file from time to time and at the end. A stop request
// (a signal, KeyboardInterrupt) ends it within about a step of every point under way.
#pragma once

#include <functional>
#include <string>

#include "run/sweep_config.hpp"

namespace hxtube {

struct SweepOptions {
    std::string out;
    bool resume = false;
    bool force = false;
    bool quiet = false;
    int threads = 0;                   // per rank; 0: OpenMP's default
    double snapshot_interval_s = 2.0;  // results file rewritten at most this often
    // This run's share of the points, those with id % slice_count == slice_index (an array job's
    // task; `hxtube merge` joins the slices' files).
    std::int64_t slice_index = 0, slice_count = 1;
    bool in_slice(std::int64_t id) const { return id % slice_count == slice_index; }
    // How many of a sweep's `all` points are in the slice.
    std::int64_t slice_size(std::int64_t all) const { return all / slice_count + (all % slice_count > slice_index ? 1 : 0); }
    // What the journal is of: the sweep, and the slice of it.
    std::string journal_fingerprint(const SweepPlan& plan) const;
    // Called on rank 0's main thread about every kProgressInterval_s and once at the end, with
    // the points done so far (of this slice): the Python bindings report progress and look for
    // KeyboardInterrupt there (request_stop).
    std::function<void(std::int64_t done, std::int64_t failed, std::int64_t total)> on_progress;
};

inline constexpr double kProgressInterval_s = 0.1;

struct SweepSummary {
    std::int64_t total = 0, done = 0, failed = 0, computed = 0;
    double wall_time_s = 0;
    int ranks = 1, threads_per_rank = 1;
    bool is_root = true;
    // A stop was requested (hxtube/core/stop_request.hpp): the points under way were dropped, the
    // results file holds the journalled ones and the journal stays for --resume.
    bool interrupted = false;
};

// MPI is initialised only when the process was started by mpirun (or srun); a plain start runs
// without it. One instance per process, for the duration of the command.
class MpiSession {
public:
    // `from_launcher` false: this process runs alone even when a launcher started it (the
    // Python bindings, whose interpreter may run under mpirun for reasons of its own).
    explicit MpiSession(bool from_launcher = true);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    bool active() const { return active_; }
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    bool active_ = false;
    int rank_ = 0, size_ = 1;
};

SweepSummary run_sweep(const SweepPlan& plan, const SweepOptions& opt, const MpiSession& mpi);

}  // namespace hxtube
