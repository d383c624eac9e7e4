// The sweep journal: every finished point appended as one JSON line and flushed at once, so a
// kill at any moment loses at most the line being written. `--resume` reads it back.
#pragma once

#include <cstdio>
#include <map>
#include <string>

#include "point_runner.hpp"

namespace hxtube {

class Journal {
public:
    // Starts a new journal (truncating) or, with append, continues an existing one.
    Journal(const std::string& path, const std::string& config_hash, std::size_t points_total, bool append);
    ~Journal();
    Journal(const Journal&) = delete;
    Journal& operator=(const Journal&) = delete;

    void append(const PointResult& r);
    void remove();  // once the results file holds everything

    // The points a journal holds; a torn last line (killed mid-write) is ignored. Throws
    // ConfigError if the journal belongs to another configuration.
    static std::map<std::int64_t, PointResult> read(const std::string& path, const std::string& config_hash);

private:
    std::string path_;
    std::FILE* f_ = nullptr;
};

}  // namespace hxtube
