#include "provenance.hpp"

#include <Eigen/Core>
#include <fmt/format.h>
#include <hdf5.h>
#include <unistd.h>

#include <chrono>
#include <ctime>

namespace hxtube {

namespace {
std::string& command_line() {
    static std::string c;
    return c;
}
}  // namespace

void record_command_line(int argc, char** argv) {
    std::string& c = command_line();
    c.clear();
    for (int i = 0; i < argc; ++i) {
        if (i) c += ' ';
        c += argv[i];
    }
}

std::string version_text() { return fmt::format("hxtube {} (commit {})", HXTUBE_VERSION, HXTUBE_GIT_COMMIT); }

nlohmann::json provenance() {
    char host[256] = {0};
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    return {{"hxtube_version", HXTUBE_VERSION},
            {"git_commit", HXTUBE_GIT_COMMIT},
            {"command_line", command_line()},
            {"utc_time", when},
            {"host", host},
            {"libraries",
             {{"hdf5", fmt::format("{}.{}.{}", major, minor, release)},
              {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
              {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                            NLOHMANN_JSON_VERSION_PATCH)},
              {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)}}}};
}

const std::vector<ProvenanceField>& provenance_fields() {
    static const std::vector<ProvenanceField> f{
        {"git_commit", "git commit of the hxtube that wrote the file"},
        {"command_line", "the command line that wrote the file"},
        {"utc_time", "when the file was written, UTC (ISO 8601)"},
        {"host", "the host that wrote the file"}};
    return f;
}

}  // namespace hxtube
