// A request from outside a run to stop it early: a signal (Ctrl-C, a cluster's time limit) or
// Python's KeyboardInterrupt. The time loop checks it after every accepted step and ends the run
// with StepStatus::interrupted, so that a point under way ends within a step, not a run. It is
// process-wide because a signal is; a signal handler may set it (the flag is lock-free).
#pragma once

#include <atomic>

namespace hxtube {

namespace detail {
inline std::atomic<bool> stop_requested_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler sets the stop request");
}  // namespace detail

inline void request_stop() noexcept { detail::stop_requested_flag.store(true, std::memory_order_relaxed); }
inline void clear_stop_request() noexcept { detail::stop_requested_flag.store(false, std::memory_order_relaxed); }
inline bool stop_requested() noexcept { return detail::stop_requested_flag.load(std::memory_order_relaxed); }

}  // namespace hxtube
