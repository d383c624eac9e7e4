// Shared fixtures for the tests: the paper's parameters and a few run helpers.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

#include "config_reader.hpp"
#include "hxtube/analyses/single_run.hpp"
#include "run_config.hpp"
#include "spec_helpers.hpp"

namespace hxtube::test {

inline std::string source_path(const std::string& rel) { return std::string(HXTUBE_SOURCE_DIR) + "/" + rel; }

// A file in a test's own scratch directory under the system's temporary directory.
inline std::filesystem::path scratch_in(const std::string& dir, const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / dir;
    std::filesystem::create_directories(d);
    return d / name;
}

// A shell command's exit code; Open MPI may run as root here (CI is root).
inline int sh(const std::string& cmd) {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    return WEXITSTATUS(std::system(cmd.c_str()));
}

// The config path a run config's error names, or "(none)" when it parses.
inline std::string config_error_path(const nlohmann::json& doc) {
    try {
        parse_run_config(doc);
    } catch (const ConfigError& e) {
        return e.path();
    }
    return "(none)";
}

// Under the sanitizers (tools/run_tests.sh sets HXTUBE_SANITIZED) the tests that converge a
// result over many runs make one pass or none: the sanitizers look for memory and UB errors,
// which the first run exercises as well as the rest, and each run costs several times more. A
// test that makes none is marked `* doctest::skip(test::sanitized())`, so that the run reports
// it as skipped.
inline bool sanitized() { return std::getenv("HXTUBE_SANITIZED") != nullptr; }

// How a process ended: its exit code, or the signal that killed it, or a hang we ended.
struct Ended {
    int code = -1;      // exit code when it exited
    int signal = 0;     // the signal that killed it
    bool hung = false;  // still running after the timeout (then killed)
    bool exited() const { return signal == 0 && !hung; }
};

// Runs argv (no shell, so a crash is seen as the signal it is) with stdout and stderr to
// `out` (or /dev/null), ending it after `timeout` by SIGKILL, or by `stop` (SIGINT, SIGTERM),
// which it then has `grace` to act on before it counts as hung.
inline Ended spawn(std::vector<std::string> args, const std::string& out = "/dev/null",
                   std::chrono::milliseconds timeout = std::chrono::seconds(60), int stop = SIGKILL,
                   std::chrono::milliseconds grace = std::chrono::seconds(10)) {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    Ended e;
    const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return e;
    auto until = std::chrono::steady_clock::now() + timeout;
    bool stopped = false;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > until) {
            if (stop != SIGKILL && !stopped) {
                kill(pid, stop);
                stopped = true;
                until = std::chrono::steady_clock::now() + grace;
                continue;
            }
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            e.hung = true;
            return e;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
    else e.code = WEXITSTATUS(status);
    return e;
}

// The hxtube executable under test.
inline std::string binary() { return HXTUBE_BINARY; }

// A six-point transient sweep of the 2-DOF tube over K and mu0, each run `duration_s` long.
inline nlohmann::json small_sweep(double duration_s = 0.005) {
    nlohmann::json j = nlohmann::json::parse(R"({
      "base": {"initial": {"y_m": 0.17e-3, "vz_m_per_s": 0.34}},
      "axes": [{"path": "/support/K_N_per_m", "start": 1e6, "stop": 1e8, "num": 3, "scale": "log"},
               {"path": "/support/friction/mu0", "values": [0.2, 0.4]}],
      "analyses": {"transient": {}}})");
    j["base"]["integration"]["duration_s"] = duration_s;
    return j;
}

// The paper's Section 5 support and fluid, as FilmGeometry.
inline FilmGeometry paper_geometry(double LD = 0.5) {
    SupportParams s;
    s.length_over_diameter = LD;
    return {s.R(), s.clearance_m, s.L()};
}

// Case 1 of the paper (free decaying orbit) at a given step and scheme.
inline RunSpec case1(double dt = 1e-6, Scheme scheme = Scheme::rk4_added_mass) {
    RunSpec r = parse_run_config(read_json_file(source_path("configs/case1.json"))).spec;
    r.integration.dt_s = dt;
    r.integration.scheme = scheme;
    r.keep_history = false;
    return r;
}


}  // namespace hxtube::test
