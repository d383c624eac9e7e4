#include "run/sweep_runner.hpp"

#include <mpi.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "config_reader.hpp"
#include "hxtube/core/stop_request.hpp"
#include "storage/journal.hpp"
#include "storage/results_file.hpp"

namespace hxtube {

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

enum Tag : int { kRequest = 1, kWork = 2, kResult = 3, kDone = 4 };

// How long the communication thread sleeps when nothing happens: short against a point's cost
// (milliseconds to seconds), long enough not to spin a core.
constexpr auto kIdleWait = std::chrono::milliseconds(2);
// Points shorter than this (about 25 request round trips) are prefetched by worker ranks, about
// kPrefetchSpan_s of work per thread.
constexpr double kPrefetchBelow_s = 0.1;
constexpr double kPrefetchSpan_s = 0.02;
// After a stop request rank 0 waits this long for the points the other ranks finish (theirs
// end within a step when mpirun passed the signal on, as it does) before it writes the file:
// well inside the seconds mpirun and batch systems leave between SIGTERM and SIGKILL.
constexpr auto kStopGrace = std::chrono::milliseconds(500);

// Work handed to this rank's compute threads and the results they hand back.
class LocalQueues {
public:
    void push_work(std::int64_t id) {
        { std::lock_guard l(m_); work_.push_back(id); }
        cv_work_.notify_one();
    }
    void close_work() {
        { std::lock_guard l(m_); closed_ = true; }
        cv_work_.notify_all();
    }
    // Drops the queued points (an I/O failure ends the sweep; the journal keeps what is done).
    void abandon() {
        { std::lock_guard l(m_); work_.clear(); closed_ = true; }
        cv_work_.notify_all();
    }
    std::optional<std::int64_t> pop_work() {
        std::unique_lock l(m_);
        cv_work_.wait(l, [&] { return !work_.empty() || closed_; });
        if (work_.empty()) return std::nullopt;
        const std::int64_t id = work_.front();
        work_.pop_front();
        ++running_;
        return id;
    }
    // Rank 0 serves remote requests from the same list its own threads draw from.
    std::optional<std::int64_t> take_for_remote() {
        std::lock_guard l(m_);
        if (work_.empty()) return std::nullopt;
        const std::int64_t id = work_.front();
        work_.pop_front();
        return id;
    }
    void push_result(PointResult r) {
        { std::lock_guard l(m_); results_.push_back(std::move(r)); --running_; }
        cv_main_.notify_one();
    }
    std::deque<PointResult> take_results() {
        std::lock_guard l(m_);
        std::deque<PointResult> out;
        out.swap(results_);
        return out;
    }
    // Points this rank holds: queued plus being computed.
    std::size_t held() {
        std::lock_guard l(m_);
        return work_.size() + static_cast<std::size_t>(running_);
    }
    bool idle() {
        std::lock_guard l(m_);
        return work_.empty() && running_ == 0 && results_.empty();
    }
    void wait_main() {
        std::unique_lock l(m_);
        cv_main_.wait_for(l, kIdleWait, [&] { return !results_.empty(); });
    }

private:
    std::mutex m_;
    std::condition_variable cv_work_, cv_main_;
    std::deque<std::int64_t> work_;
    std::deque<PointResult> results_;
    int running_ = 0;
    bool closed_ = false;
};

// The OpenMP team that computes points; runs beside the communication (main) thread, which
// alone calls MPI (MPI_THREAD_FUNNELED). Joined however the main thread leaves: on an
// exception (a full disk) the queue is dropped and the points under way finish first.
class ComputeTeam {
public:
    ComputeTeam(const SweepPlan& plan, LocalQueues& q, int threads)
        : q_(q), thread_([&plan, &q, threads] {
#pragma omp parallel num_threads(threads)
              while (auto id = q.pop_work()) q.push_result(run_point(plan, plan.points[static_cast<std::size_t>(*id)]));
          }) {}
    ~ComputeTeam() {
        if (thread_.joinable()) {
            q_.abandon();
            thread_.join();
        }
    }
    ComputeTeam(const ComputeTeam&) = delete;
    ComputeTeam& operator=(const ComputeTeam&) = delete;
    void join() { thread_.join(); }

private:
    LocalQueues& q_;
    std::thread thread_;
};

// The progress line on stderr (unless quiet) and the options' on_progress callback, each at its
// own pace.
class Progress {
public:
    Progress(const SweepOptions& opt, std::int64_t total, std::int64_t already)
        : quiet_(opt.quiet), tty_(isatty(STDERR_FILENO)), total_(total), already_(already), start_(Clock::now()),
          last_(start_), last_callback_(start_), callback_(opt.on_progress) {}
    void update(std::int64_t done, std::int64_t failed, bool final = false) {
        if (callback_ && (final || seconds(Clock::now() - last_callback_) >= kProgressInterval_s)) {
            last_callback_ = Clock::now();
            callback_(done, failed, total_);
        }
        if (quiet_) return;
        const auto now = Clock::now();
        const double since = seconds(now - last_);
        if (!final && since < (tty_ ? 0.2 : 10.0)) return;
        last_ = now;
        const double el = seconds(now - start_);
        const double rate = el > 0 ? static_cast<double>(done - already_) / el : 0.0;
        const std::string eta = rate > 0 ? fmt::format("{:.0f} s", static_cast<double>(total_ - done) / rate) : "?";
        const std::string line = fmt::format("sweep: {}/{} points, {} failed, {:.3g} points/s, ETA {}", done, total_,
                                             failed, rate, final ? "0 s" : eta);
        if (tty_) fmt::print(stderr, "\r{:<78}{}", line, final ? "\n" : "");
        else fmt::print(stderr, "{}\n", line);
        std::fflush(stderr);
    }

private:
    bool quiet_, tty_;
    std::int64_t total_, already_;
    Clock::time_point start_, last_, last_callback_;
    std::function<void(std::int64_t, std::int64_t, std::int64_t)> callback_;
};

void send_string(const std::string& s, int dest, int tag) {
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string recv_string(const MPI_Status& st) {
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string s(static_cast<std::size_t>(n), '\0');
    MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return s;
}

// The points of this slice a resumed sweep's journal holds (none when not resuming).
std::map<std::int64_t, PointResult> journaled_points(const SweepPlan& plan, const SweepOptions& opt,
                                                     const std::string& journal_path, const std::string& fingerprint) {
    std::map<std::int64_t, PointResult> done;
    if (opt.resume && std::filesystem::exists(journal_path)) {
        done = Journal::read(journal_path, fingerprint, plan.points.size());
        std::erase_if(done, [&](const auto& d) { return !opt.in_slice(d.first); });
    }
    return done;
}

// A worker rank's request for points, answered with up to as many as it wants.
void answer_request(const MPI_Status& st, LocalQueues& q, int ranks, int threads) {
    int want = 0;
    MPI_Recv(&want, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    // Guided self-scheduling: never more than half a fair share of what is left, so
    // the last points still spread over every rank.
    const auto fair = static_cast<int>(q.held() / (2 * static_cast<std::size_t>(ranks * threads)));
    want = std::max(1, std::min(want, fair));
    std::vector<std::int64_t> ids;
    while (static_cast<int>(ids.size()) < want)
        if (auto id = q.take_for_remote()) ids.push_back(*id); else break;
    MPI_Send(ids.data(), static_cast<int>(ids.size()), MPI_INT64_T, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
}

// Every message the worker ranks have sent so far: requests answered, results recorded. Returns
// how many of them said they are done.
template <class Record>
int receive_from_workers(LocalQueues& q, int ranks, int threads, Record& record) {
    int finished = 0, flag = 0;
    MPI_Status st;
    while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), flag) {
        if (st.MPI_TAG == kRequest) {
            answer_request(st, q, ranks, threads);
        } else if (st.MPI_TAG == kResult) {
            record(point_result_from_json(nlohmann::json::parse(recv_string(st))));
        } else if (st.MPI_TAG == kDone) {
            int dummy = 0;
            MPI_Recv(&dummy, 1, MPI_INT, st.MPI_SOURCE, kDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            ++finished;
        }
    }
    return finished;
}

// After a stop request: no more points for anyone; the ones under way end within a step, and
// the results come in (`collect`) until `finished` or for kStopGrace at most.
template <class Finished, class Collect>
void drain_after_stop(LocalQueues& q, Finished&& finished, Collect&& collect) {
    q.abandon();
    const auto until = Clock::now() + kStopGrace;
    while (!finished() && Clock::now() < until) {
        collect();
        q.wait_main();
    }
    collect();
}

// Rank 0: hands out points, collects results, journals them and keeps the file up to date.
SweepSummary run_root(const SweepPlan& plan, const SweepOptions& opt, const MpiSession& mpi, int threads) {
    const std::string journal_path = opt.out + ".journal", fingerprint = opt.journal_fingerprint(plan);
    std::map<std::int64_t, PointResult> done = journaled_points(plan, opt, journal_path, fingerprint);
    Journal journal(journal_path, fingerprint, plan.points.size(), opt.resume && std::filesystem::exists(journal_path));

    SweepSummary sum;
    const auto all = static_cast<std::int64_t>(plan.points.size());
    sum.total = opt.slice_size(all);
    sum.ranks = mpi.size();
    sum.threads_per_rank = threads;
    for (const auto& [id, r] : done) sum.failed += !r.out.failure.empty();
    const auto start = Clock::now();
    auto snapshot = [&](bool complete) {
        SnapshotInfo info;
        info.ranks = mpi.size();
        info.threads_per_rank = threads;
        info.wall_time_s = seconds(Clock::now() - start);
        info.complete = complete;
        info.slice_index = opt.slice_index;
        info.slice_count = opt.slice_count;
        write_results_snapshot(opt.out, plan, done, info);
    };
    const auto everything = [&] { return static_cast<std::int64_t>(done.size()) == sum.total; };
    snapshot(everything());

    LocalQueues q;
    for (std::int64_t id = opt.slice_index; id < all; id += opt.slice_count)
        if (!done.count(id)) q.push_work(id);
    q.close_work();
    ComputeTeam compute(plan, q, threads);

    Progress progress(opt, sum.total, static_cast<std::int64_t>(done.size()));
    auto record = [&](PointResult r) {
        if (r.interrupted) return;
        journal.append(r);
        sum.failed += !r.out.failure.empty();
        ++sum.computed;
        done[r.id] = std::move(r);
    };
    int workers = mpi.size() - 1;
    auto last_snapshot = Clock::now();
    auto collect = [&] {
        if (mpi.active()) workers -= receive_from_workers(q, mpi.size(), threads, record);
        for (PointResult& r : q.take_results()) record(std::move(r));
    };
    while (!stop_requested()) {
        collect();
        progress.update(static_cast<std::int64_t>(done.size()), sum.failed);
        if (seconds(Clock::now() - last_snapshot) >= opt.snapshot_interval_s) {
            snapshot(false);
            last_snapshot = Clock::now();
        }
        if (workers == 0 && q.idle() && everything()) break;
        q.wait_main();
    }
    sum.interrupted = stop_requested();
    if (sum.interrupted) drain_after_stop(q, [&] { return workers == 0 && q.idle(); }, collect);
    compute.join();
    sum.interrupted = sum.interrupted && !everything();
    snapshot(everything());
    if (everything()) journal.remove();
    sum.done = static_cast<std::int64_t>(done.size());
    sum.wall_time_s = seconds(Clock::now() - start);
    progress.update(sum.done, sum.failed, true);
    return sum;
}

// Other ranks: ask rank 0 for points whenever a local thread is idle, and send results back.
// Points that take long against the request round trip are not prefetched (a point queued here
// while another rank idles lengthens the tail by a whole point); short ones are, about
// kPrefetchSpan_s worth per thread, to hide the round trip.
SweepSummary run_worker(const SweepPlan& plan, int threads) {
    LocalQueues q;
    ComputeTeam compute(plan, q, threads);
    bool waiting = false, exhausted = false;
    double busy_s = 0;
    std::int64_t finished = 0;
    std::optional<Clock::time_point> stopped;
    while (true) {
        if (stop_requested() && !stopped) {
            stopped = Clock::now();
            exhausted = true;
            q.abandon();
        }
        const double mean = finished > 0 ? busy_s / static_cast<double>(finished) : INFINITY;
        const double depth = mean < kPrefetchBelow_s ? std::min(256.0, 1.0 + std::ceil(kPrefetchSpan_s / mean)) : 1.0;
        const auto room = static_cast<std::size_t>(depth) * static_cast<std::size_t>(threads);
        if (!exhausted && !waiting && q.held() < room) {
            const int want = static_cast<int>(room - q.held());
            MPI_Send(&want, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
            waiting = true;
        }
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(0, kWork, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            int n = 0;
            MPI_Get_count(&st, MPI_INT64_T, &n);
            std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
            MPI_Recv(ids.data(), n, MPI_INT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (!stopped)
                for (std::int64_t id : ids) q.push_work(id);
            waiting = false;
            if (n == 0 && !stopped) {
                exhausted = true;
                q.close_work();
            }
        }
        for (PointResult& r : q.take_results()) {
            if (r.interrupted) continue;
            busy_s += r.out.row.value("wall_time_s", 0.0);
            ++finished;
            send_string(to_json(r).dump(), 0, kResult);
        }
        // Stopping, a request still unanswered is waited for only as long as rank 0 waits.
        const bool gave_up = stopped && Clock::now() - *stopped > kStopGrace;
        if (exhausted && q.idle() && (!waiting || gave_up)) break;
        q.wait_main();
    }
    compute.join();
    const int dummy = 0;
    MPI_Send(&dummy, 1, MPI_INT, 0, kDone, MPI_COMM_WORLD);
    SweepSummary s;
    s.is_root = false;
    s.interrupted = stopped.has_value();
    return s;
}

}  // namespace

std::string SweepOptions::journal_fingerprint(const SweepPlan& plan) const {
    return slice_count == 1 ? plan.config_hash : fmt::format("{} slice {}/{}", plan.config_hash, slice_index, slice_count);
}

MpiSession::MpiSession(bool from_launcher) {
    // Started by a launcher? Open MPI, MPICH/Hydra and Slurm each set one of these.
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_PROCID"})
        active_ = active_ || (from_launcher && std::getenv(v) != nullptr);
    if (!active_) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    if (active_) MPI_Finalize();
}

SweepSummary run_sweep(const SweepPlan& plan, const SweepOptions& opt, const MpiSession& mpi) {
    const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
    if (mpi.rank() == 0) return run_root(plan, opt, mpi, threads);
    return run_worker(plan, threads);
}

}  // namespace hxtube
