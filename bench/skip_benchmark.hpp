// Work a run can leave out, each measured: the CPU time with and without the skip, side by side
// in one run, and how much the results move (zero, or below a stated bound).
#pragma once

#include <string>
#include <vector>

namespace hxtube {

struct SkipMeasurement {
    std::string name;         // what is skipped
    std::string case_name;    // on what
    double cpu_with_skip_s = 0, cpu_without_skip_s = 0;  // minimum over the repeats
    double effect = 0;        // largest change of the results, in `effect_measure`
    std::string effect_measure;
};

std::vector<SkipMeasurement> benchmark_skips(int repeats, bool quick);

}  // namespace hxtube
