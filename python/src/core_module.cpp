// hxtube._core: the run and the sweep of the command line, for Python. Configs and summaries
// cross as JSON text (the package's Python side converts), so that one parser and one set of
// checks serve both; the GIL is released while the kernel runs.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "config_reader.hpp"
#include "hxtube/core/stop_request.hpp"
#include "provenance.hpp"
#include "run/config_document.hpp"
#include "run/run_job.hpp"
#include "run/sweep_job.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace {

// A config given as a file is read as the command line reads it (relative base_config paths
// resolve against its folder); one given as JSON text resolves against `base_dir`.
json load(const std::string& config, bool is_file, const std::string& base_dir, const std::vector<std::string>& sets) {
    json doc = is_file ? hxtube::read_json_file(config) : hxtube::parse_json_or_discarded(config);
    if (doc.is_discarded()) throw hxtube::ConfigError("", "config error: the config is not valid JSON");
    return hxtube::prepared_config(std::move(doc), base_dir, {}, sets);
}

// A stop request lives for one call: whatever ends the call (an exception too) clears it, so that
// a sweep's interruption never reaches the next call.
struct StopRequestScope {
    StopRequestScope() { hxtube::clear_stop_request(); }
    ~StopRequestScope() { hxtube::clear_stop_request(); }
    StopRequestScope(const StopRequestScope&) = delete;
    StopRequestScope& operator=(const StopRequestScope&) = delete;
};

std::string run(const std::string& config, bool is_file, const std::vector<std::string>& sets, const std::string& out,
                double max_steps, bool force) {
    const StopRequestScope scope;
    return hxtube::run_job(load(config, is_file, ".", sets), out, max_steps, force).dump();
}

// The sweep on this thread, the interpreter's lock released but for `progress` and the check
// for KeyboardInterrupt every hxtube::kProgressInterval_s: an interrupt (or an exception from
// `progress`) stops the sweep as SIGINT stops the command line's, the journalled points written,
// and is raised once it has.
std::string sweep(const std::string& config, bool is_file, const std::string& base_dir,
                  const std::vector<std::string>& sets, const std::string& out, int threads, bool resume, bool force,
                  double max_steps, const py::object& progress) {
    const hxtube::SweepPlan plan = hxtube::parse_sweep_config(load(config, is_file, base_dir, sets), base_dir, max_steps);
    hxtube::SweepOptions opt;
    opt.out = out;
    opt.threads = threads;
    opt.resume = resume;
    opt.force = force;
    opt.quiet = true;
    std::optional<py::error_already_set> raised;
    opt.on_progress = [&](std::int64_t done, std::int64_t failed, std::int64_t total) {
        const py::gil_scoped_acquire gil;
        if (raised) return;
        try {
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!progress.is_none()) progress(done, failed, total);
        } catch (py::error_already_set& e) {
            raised = std::move(e);
            hxtube::request_stop();
        }
    };
    const hxtube::MpiSession alone(false);
    const StopRequestScope scope;
    std::optional<hxtube::SweepJob> job;
    {
        const py::gil_scoped_release released;
        job = hxtube::run_sweep_job(plan, opt, alone);
    }
    if (raised) throw std::move(*raised);
    const hxtube::SweepSummary& s = job->summary;
    return json{{"points", s.done},     {"computed", s.computed}, {"failed", s.failed},
                {"wall_time_s", s.wall_time_s}, {"threads", s.threads_per_rank}, {"was_complete", job->was_complete}}
        .dump();
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "hxtube's kernel: run one tube, run a sweep (JSON text in, JSON text out)";
    py::register_exception<hxtube::ConfigError>(m, "ConfigError", PyExc_ValueError);
    m.attr("version") = hxtube::version_text();
    m.def("run", &run, py::arg("config"), py::arg("is_file"), py::arg("sets"), py::arg("out"), py::arg("max_steps"),
          py::arg("force"),
          py::call_guard<py::gil_scoped_release>());
    m.def("sweep", &sweep, py::arg("config"), py::arg("is_file"), py::arg("base_dir"), py::arg("sets"), py::arg("out"),
          py::arg("threads"), py::arg("resume"), py::arg("force"), py::arg("max_steps"), py::arg("progress") = py::none());
    m.attr("default_max_steps") = hxtube::kDefaultMaxPlannedSteps;
}
