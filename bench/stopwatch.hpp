// Wall-clock timing for the benchmarks: the seconds one call takes, and the least of several.
#pragma once

#include <algorithm>
#include <chrono>
#include <limits>

namespace hxtube {

template <class F>
double seconds(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class F>
double min_seconds(int repeats, F&& f) {
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) best = std::min(best, seconds(f));
    return best;
}

}  // namespace hxtube
