#include "storage/journal.hpp"

#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "config_reader.hpp"

namespace hxtube {

namespace {

constexpr const char* kCheck = "fnv1a";

std::string checksum(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) { h ^= c; h *= 1099511628211ull; }
    return fmt::format("{:016x}", h);
}

// The line's object without its checksum, if the checksum matches; null otherwise.
nlohmann::json verified(const std::string& line) {
    nlohmann::json j = parse_json_or_discarded(line);
    if (!j.is_object() || !j.contains(kCheck) || !j[kCheck].is_string()) return nullptr;
    const std::string sum = j[kCheck].get<std::string>();
    j.erase(kCheck);
    return checksum(j.dump()) == sum ? j : nlohmann::json(nullptr);
}

bool has_header(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    return std::getline(in, line) && !line.empty();
}

}  // namespace

Journal::Journal(const std::string& path, const std::string& fingerprint, std::size_t total, bool append)
    : path_(path) {
    bool torn = false;
    const bool header = append && has_header(path);
    if (header) {
        // A kill mid-write leaves a line without its newline; end it so the next one stays whole.
        std::ifstream in(path, std::ios::binary | std::ios::ate);
        if (in && in.tellg() > 0) {
            in.seekg(-1, std::ios::end);
            torn = in.get() != '\n';
        }
    }
    f_ = std::fopen(path.c_str(), header ? "a" : "w");
    if (!f_) throw std::runtime_error("cannot write the journal " + path);
    if (torn) write_line("");
    if (!header)
        write_line(nlohmann::json{{"hxtube_journal", 2}, {"fingerprint", fingerprint}, {"points_total", total}}.dump());
}

Journal::~Journal() {
    if (f_) std::fclose(f_);
}

void Journal::write_line(const std::string& text) {
    const std::string line = text + "\n";
    // Into the kernel at once: survives the process being killed.
    if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
        throw std::runtime_error("cannot write the journal " + path_ + " (disk full?)");
}

void Journal::append(const PointResult& r) {
    nlohmann::json j = to_json(r);
    j[kCheck] = checksum(j.dump());
    write_line(j.dump());
}

void Journal::remove() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
    std::remove(path_.c_str());
}

std::map<std::int64_t, PointResult> Journal::read(const std::string& path, const std::string& fingerprint,
                                                  std::size_t points_total) {
    std::map<std::int64_t, PointResult> out;
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line) || line.empty()) return out;  // empty: nothing journaled yet
    const nlohmann::json header = parse_json_or_discarded(line);
    if (!header.is_object() || header.value("fingerprint", "") != fingerprint)
        throw ConfigError("/", fmt::format("config error: {} belongs to a different sweep configuration; "
                                           "run without --resume (and with --force) to start over", path));
    while (std::getline(in, line)) {
        const nlohmann::json j = verified(line);
        if (j.is_null()) continue;  // cut short, edited or corrupted: computed again
        try {
            PointResult r = point_result_from_json(j);
            if (r.id < 0 || r.id >= static_cast<std::int64_t>(points_total)) continue;
            out[r.id] = std::move(r);
        } catch (const nlohmann::json::exception&) {
            // A line whose checksum matches but whose content is not a point (another tool's).
        }
    }
    return out;
}

}  // namespace hxtube
