// Joins the results files of a sweep's slices (`hxtube sweep --slice K/N`, one per array-job
// task) into the one file the whole sweep would have written: the same fingerprint and slice
// count in every part, each slice once and complete, the layout the sweep's own config gives;
// anything else is refused before anything is written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hxtube {

struct MergeSummary {
    std::int64_t points = 0, failed = 0;
};

// Throws ConfigError (naming the offending part) for parts that do not make one sweep.
MergeSummary merge_results(const std::string& out, const std::vector<std::string>& parts);

}  // namespace hxtube
