// The distribution of impact peak forces as fretting-wear and fatigue assessments read it: a
// histogram over equal bins from 0 to the largest peak and the exceedance curve, the rate of
// impacts whose peak reaches each bin's lower edge.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hxtube {

struct ImpactForceBin {
    double low_N = 0, high_N = 0;
    std::int64_t count = 0;            // impacts with low_N <= peak < high_N (the last bin: <=)
    double exceedance_rate_per_s = 0;  // impacts with peak >= low_N, per second of the window
};

// `bins` equal bins (none without impacts); `window_s` the time the impacts were counted over.
std::vector<ImpactForceBin> impact_force_distribution(std::span<const double> peaks_N, double window_s, int bins);

}  // namespace hxtube
