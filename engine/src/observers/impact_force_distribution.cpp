#include "hxtube/observers/impact_force_distribution.hpp"

#include <algorithm>
#include <cmath>

namespace hxtube {

std::vector<ImpactForceBin> impact_force_distribution(std::span<const double> peaks_N, double window_s, int bins) {
    std::vector<ImpactForceBin> out;
    if (peaks_N.empty() || bins < 1 || !(window_s > 0)) return out;
    const double top = *std::max_element(peaks_N.begin(), peaks_N.end());
    if (!(top > 0)) return out;
    const double width = top / bins;
    for (int b = 0; b < bins; ++b) out.push_back({b * width, b + 1 == bins ? top : (b + 1) * width, 0, 0.0});
    for (double p : peaks_N) {
        const auto b = std::clamp(static_cast<int>(std::floor(p / width)), 0, bins - 1);
        ++out[static_cast<std::size_t>(b)].count;
    }
    std::int64_t above = 0;
    for (auto it = out.rbegin(); it != out.rend(); ++it) {
        above += it->count;
        it->exceedance_rate_per_s = static_cast<double>(above) / window_s;
    }
    return out;
}

}  // namespace hxtube
