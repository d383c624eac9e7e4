// The sweep journal: every finished point appended as one JSON line and flushed at once, so a
// kill at any moment loses at most the line being written. `--resume` reads it back. Each line
// carries a checksum of its content; a line that fails it (cut short by a kill, edited, a bit
// flipped) is not trusted: its point is computed again.
#pragma once

#include <cstdio>
#include <map>
#include <string>

#include "run/point_runner.hpp"

namespace hxtube {

class Journal {
public:
    // Starts a new journal (truncating) or, with append, continues an existing one (writing the
    // header first if it has none, e.g. an empty file).
    Journal(const std::string& path, const std::string& fingerprint, std::size_t points_total, bool append);
    ~Journal();
    Journal(const Journal&) = delete;
    Journal& operator=(const Journal&) = delete;

    void append(const PointResult& r);
    void remove();  // once the results file holds everything

    // The points a journal holds whose lines pass their checksum and whose ids are points of
    // this sweep. Throws ConfigError if the journal belongs to another sweep.
    static std::map<std::int64_t, PointResult> read(const std::string& path, const std::string& fingerprint,
                                                    std::size_t points_total);

private:
    void write_line(const std::string& line);
    std::string path_;
    std::FILE* f_ = nullptr;
};

}  // namespace hxtube
