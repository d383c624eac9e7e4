#include "journal.hpp"

#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "config_reader.hpp"

namespace hxtube {

Journal::Journal(const std::string& path, const std::string& config_hash, std::size_t total, bool append)
    : path_(path) {
    bool torn = false;
    if (append) {
        // A kill mid-write leaves a line without its newline; end it so the next one stays whole.
        std::ifstream in(path, std::ios::binary | std::ios::ate);
        if (in && in.tellg() > 0) {
            in.seekg(-1, std::ios::end);
            torn = in.get() != '\n';
        }
    }
    f_ = std::fopen(path.c_str(), append ? "a" : "w");
    if (!f_) throw std::runtime_error("cannot write the journal " + path);
    if (torn) std::fputc('\n', f_);
    if (!append) {
        const nlohmann::json header{{"hxtube_journal", 1}, {"config_hash", config_hash}, {"points_total", total}};
        const std::string line = header.dump() + "\n";
        if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
            throw std::runtime_error("cannot write the journal " + path_ + " (disk full?)");
    }
}

Journal::~Journal() {
    if (f_) std::fclose(f_);
}

void Journal::append(const PointResult& r) {
    const std::string line = to_json(r).dump() + "\n";
    // Into the kernel at once: survives the process being killed.
    if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
        throw std::runtime_error("cannot write the journal " + path_ + " (disk full?)");
}

void Journal::remove() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
    std::remove(path_.c_str());
}

std::map<std::int64_t, PointResult> Journal::read(const std::string& path, const std::string& config_hash) {
    std::map<std::int64_t, PointResult> out;
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) return out;
    const nlohmann::json header = nlohmann::json::parse(line, nullptr, false);
    if (header.is_discarded() || header.value("config_hash", "") != config_hash)
        throw ConfigError("/", fmt::format("config error: {} belongs to a different sweep configuration; "
                                           "run without --resume (and with --force) to start over", path));
    while (std::getline(in, line)) {
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded()) continue;  // the line a kill cut short
        PointResult r = point_result_from_json(j);
        out[r.id] = std::move(r);
    }
    return out;
}

}  // namespace hxtube
