// The sweep engine end to end: expansion, the results schema, identical results whatever the
// ranks and threads, a real kill -9 and --resume, failures recorded, query errors.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <fmt/format.h>

#include "config_reader.hpp"
#include "h5.hpp"
#include "run/point_runner.hpp"
#include "run/sweep_config.hpp"
#include "storage/journal.hpp"
#include "storage/results_file.hpp"
#include "storage/run_file_tables.hpp"
#include "test_support.hpp"

extern char** environ;

using namespace hxtube;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path sweep_scratch(const std::string& name) { return test::scratch_in("hxtube_sweep_test", name); }

using test::small_sweep;

std::string write_config(const std::string& name, const json& j) {
    const fs::path p = sweep_scratch(name);
    std::ofstream(p) << j.dump(2);
    return p.string();
}

using test::sh;

using test::binary;

// The table without the wall-time column, as text, for exact comparison.
std::string table_text(const std::string& file) {
    const Table t = read_table(file, "points");
    std::string s;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
        if (t.columns[c].name == "wall_time_s") continue;
        s += t.columns[c].name + ":";
        for (std::size_t r = 0; r < t.rows; ++r) {
            if (t.is_string(c)) s += t.strings[c][r] + ";";
            else s += fmt::format("{:a};", t.numbers[c][r]);  // hex float: every bit
        }
        s += "\n";
    }
    return s;
}

}  // namespace

TEST_CASE("a sweep config expands grid, zip and tubes in a documented order") {
    json j = small_sweep();
    SweepPlan p = parse_sweep_config(j, ".");
    REQUIRE(p.points.size() == 6);
    CHECK(p.params[0].name == "K_N_per_m");
    CHECK(p.params[0].unit == "N/m");
    CHECK(p.params[1].unit == "1");
    // First axis slowest.
    CHECK(p.points[1].params[0] == test::approx(1e6));
    CHECK(p.points[1].params[1] == test::approx(0.4));
    CHECK(p.points[2].params[0] == test::approx(1e7));
    CHECK(p.points[5].spec.support.K_N_per_m == test::approx(1e8));
    j["combine"] = "zip";
    j["axes"][1]["values"] = {0.1, 0.2, 0.3};
    p = parse_sweep_config(j, ".");
    CHECK(p.points.size() == 3);
    CHECK(p.points[2].spec.support.friction.mu0 == test::approx(0.3));
    j["tubes"] = json::parse(R"([{"name": "tight", "set": {"/support/clearance_m": 0.1e-3, "/initial/y_m": 0.05e-3}},
                                 {"name": "loose", "set": {"/support/clearance_m": 0.3e-3}}])");
    p = parse_sweep_config(j, ".");
    CHECK(p.points.size() == 6);
    REQUIRE(p.params.size() == 4);  // two axes, then the tubes' keys
    CHECK(p.points[4].tube_index == 1);
    CHECK(p.points[4].spec.support.clearance_m == test::approx(0.3e-3));
    for (std::size_t i = 0; i < p.params.size(); ++i)
        if (p.params[i].name == "y_m") CHECK(p.points[4].params[i] == test::approx(0.17e-3));  // the base's, resolved
}

TEST_CASE("a swept parameter takes the unit its run-config key declares") {
    json j = small_sweep();
    j["base"]["tube"] = {{"model", "6dof"}, {"dofs", {{"rx", json::object()}}}};
    j["axes"] = {{{"path", "/tube/dofs/rx/stiffness_N_m_per_rad"}, {"values", {1.0, 2.0}}},
                 {{"path", "/tube/dofs/rx/inertia_kg_m2"}, {"values", {1e-4}}},
                 {{"path", "/excitation/0/duration_s"}, {"values", {0.01}}},
                 {{"path", "/support/friction/mu0"}, {"values", {0.3}}}};
    j["base"]["excitation"] = {{{"amplitude_N", 1.0}, {"frequency_Hz", 50.0}}};
    const SweepPlan p = parse_sweep_config(j, ".");
    CHECK(p.params[0].unit == "N m/rad");
    CHECK(p.params[1].unit == "kg m^2");
    CHECK(p.params[2].unit == "s");
    CHECK(p.params[3].unit == "1");
    // Only numbers can be swept.
    j["axes"] = {{{"path", "/film/inertia"}, {"values", {1.0}}}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(j, "."), doctest::Contains("/axes/0/path"), ConfigError);
}

TEST_CASE("sweep config errors name the sweep key and the point") {
    auto error = [](const json& j) {
        try { parse_sweep_config(j, "."); } catch (const ConfigError& e) { return std::string(e.what()); }
        return std::string("(no error)");
    };
    json j = small_sweep();
    j["axes"][0]["path"] = "/suport/K_N_per_m";
    CHECK(error(j).find("/axes/0/path") != std::string::npos);
    j = small_sweep();
    j["axes"][0] = {{"path", "/support/clearance_m"}, {"values", {2e-4, -1e-4}}};
    const std::string e = error(j);
    CHECK(e.find("sweep point 2") != std::string::npos);
    CHECK(e.find("/support/clearance_m") != std::string::npos);
    j = small_sweep();
    j["analyses"] = json::object();
    CHECK(error(j).find("/analyses") != std::string::npos);
    j = small_sweep();
    j["analyses"] = {{"frequency_response", json::object()}};  // the base has no excitation
    CHECK(error(j).find("excitation_index") != std::string::npos);
}

TEST_CASE("the checked-in results_schema/sweep_results.json is the layout the declarations generate") {
    // Regenerate with: build/hxtube schema > results_schema/sweep_results.json
    // The shipped binary's layout: this test binary also registers test-only analyses.
    const std::string out = sweep_scratch("schema.json").string();
    REQUIRE(sh(binary() + " schema > " + out) == 0);
    CHECK(read_json_file(test::source_path("results_schema/sweep_results.json")) == read_json_file(out));
}

TEST_CASE("the results file matches the generated layout") {
    json j = small_sweep();
    j["base"]["excitation"] = {{{"direction", "z"}, {"amplitude_N", 0.6}, {"frequency_Hz", 85.0}}};
    j["axes"] = {{{"path", "/excitation/0/amplitude_N"}, {"values", {0.6}}}};
    j["analyses"] = json::parse(R"({"transient": {}, "frequency_response": {"band_Hz": [80, 90], "num": 3,
                                    "refine_levels": 0, "min_cycles": 5, "max_cycles": 10}})");
    const std::string cfg = write_config("schema.json", j), out = sweep_scratch("schema.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q") == 0);
    const json schema = results_schema();
    h5::Handle f = h5::open_file_read(out);
    for (const json& a : schema["root_attributes"]) CHECK_MESSAGE(H5Aexists(f.get(), a["name"].get<std::string>().c_str()) > 0, a["name"]);
    const SweepPlan plan = parse_sweep_config(j, ".");
    const std::vector<Column> expected = point_columns(plan);
    const Table t = read_table(out, "points");
    REQUIRE(t.columns.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(t.columns[i].name == expected[i].name);
        CHECK(t.columns[i].dtype == expected[i].dtype);
        CHECK(t.columns[i].unit == expected[i].unit);
    }
    for (const char* table : {"frequency_response", "impacts"}) {
        const Table tt = read_table(out, table);
        const json& fields = schema["datasets"][table]["fields"];
        REQUIRE(tt.columns.size() == fields.size());
        for (std::size_t i = 0; i < fields.size(); ++i) {
            CHECK(tt.columns[i].name == fields[i]["name"]);
            CHECK(tt.columns[i].dtype == fields[i]["dtype"]);
            CHECK(tt.columns[i].unit == fields[i]["unit"]);
        }
    }
    CHECK(read_table(out, "frequency_response").rows == 3);
    CHECK(read_root_attribute(out, "complete") == "1");
    CHECK(read_root_attribute(out, "points_done") == "1");
    const json prov = json::parse(read_root_attribute(out, "provenance"));
    CHECK(prov["command_line"].get<std::string>().find(" sweep " + cfg) != std::string::npos);
    CHECK(prov["git_commit"].get<std::string>().size() > 0);
    CHECK(prov["libraries"].contains("hdf5"));
}

TEST_CASE("results are identical for 1 thread, 2 threads and 2 MPI ranks, grids and sampling designs alike") {
    json lhs = small_sweep();
    lhs["combine"] = "latin_hypercube";
    lhs["samples"] = 8;
    lhs["seed"] = 5;
    lhs["axes"] = json::parse(R"([{"path": "/support/K_N_per_m", "distribution": "log_uniform", "low": 1e6, "high": 1e8},
        {"path": "/support/friction/mu0", "distribution": "normal", "mean": 0.4, "std": 0.1, "low": 0.1}])");
    for (const json& doc : {small_sweep(), lhs}) {
        CAPTURE(doc.dump());
        const std::string cfg = write_config("same.json", doc);
        const std::string a = sweep_scratch("same1.h5").string(), b = sweep_scratch("same2.h5").string(), c = sweep_scratch("same_mpi.h5").string();
        REQUIRE(sh(binary() + " sweep " + cfg + " --out " + a + " --force -q --threads 1") == 0);
        REQUIRE(sh(binary() + " sweep " + cfg + " --out " + b + " --force -q --threads 2") == 0);
        REQUIRE(sh(fmt::format("OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe {} sweep {} --out {} --force -q > /dev/null 2>&1",
                               binary(), cfg, c)) == 0);
        const std::string ta = table_text(a);
        CHECK(ta.find("max_normal_force_N") != std::string::npos);
        CHECK(ta == table_text(b));
        CHECK(ta == table_text(c));
    }
}

TEST_CASE("many ranks on two cores: only rank 0 looks at the output, so a late rank does not find its journal") {
    // Each rank used to check --out itself: one starting after rank 0 had begun the journal
    // refused "an interrupted sweep" and aborted the job (4 of 5 runs of 8 ranks here).
    const std::string cfg = write_config("many_ranks.json", small_sweep()), out = sweep_scratch("many_ranks.h5").string();
    for (int i = 0; i < 3; ++i) {
        CAPTURE(i);
        for (const char* ext : {"", ".journal"}) std::filesystem::remove(out + ext);  // a first run (--force skips the check)
        CHECK(sh(fmt::format("OMP_NUM_THREADS=1 mpirun -n 8 --oversubscribe {} sweep {} --out {} -q > /dev/null 2>&1",
                             binary(), cfg, out)) == 0);
        CHECK(read_root_attribute(out, "complete") == "1");
    }
}

TEST_CASE("random_response: each point's realisation from the seed and its identity, the same on any ranks and threads") {
    json j;
    j["base"] = json::parse(R"({"support": {"clearance_m": 1e-4}, "integration": {"dt_s": 1e-4},
        "excitation": [{"type": "random", "direction": "yz", "seed": 4,
                        "psd": {"frequency_Hz": [20, 200], "N2_per_Hz": [0.08, 0.08]}}]})");
    j["axes"] = {{{"path", "/support/length_over_diameter"}, {"values", {1.0, 1.0, 1.4}}}};
    j["analyses"] = json::parse(R"({"random_response": {"transient_s": 0.1, "batch_s": 0.1, "min_batches": 4,
                                                         "max_duration_s": 0.5}})");
    const std::string cfg = write_config("random_same.json", j);
    const std::string a = sweep_scratch("random1.h5").string(), b = sweep_scratch("random2.h5").string(),
                      c = sweep_scratch("random_mpi.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + a + " --force -q --threads 1") == 0);
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + b + " --force -q --threads 2") == 0);
    REQUIRE(sh("OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe " + binary() + " sweep " + cfg + " --out " + c +
               " --force -q > /dev/null 2>&1") == 0);
    const std::string ta = table_text(a);
    CHECK(ta == table_text(b));
    CHECK(ta == table_text(c));
    // Points 0 and 1 are one tube, each with its own force: their statistics differ.
    const Table t = read_table(a, "points");
    const int rms = t.index("rms_displacement_radial_m");
    REQUIRE(rms >= 0);
    CHECK(t.numbers[static_cast<std::size_t>(rms)][0] != t.numbers[static_cast<std::size_t>(rms)][1]);
}

TEST_CASE("kill -9 mid-sweep leaves a readable file; --resume computes only the missing points") {
    json j = small_sweep(0.06);  // about 0.1 s a point
    j["axes"][0]["num"] = 8;
    const std::string cfg = write_config("kill.json", j);
    const std::string out = sweep_scratch("kill.h5").string(), ref = sweep_scratch("kill_ref.h5").string();
    fs::remove(out);
    fs::remove(out + ".journal");
    const std::string bin = binary();
    std::vector<std::string> args{bin, "sweep", cfg, "--out", out, "-q", "--threads", "1", "--snapshot-interval", "0.05"};
    std::vector<char*> argv;
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    REQUIRE(posix_spawn(&pid, bin.c_str(), nullptr, nullptr, argv.data(), environ) == 0);
    // Kill once a few points are journaled.
    for (int i = 0; i < 400; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::ifstream jr(out + ".journal");
        int lines = 0;
        for (std::string l; std::getline(jr, l);) ++lines;
        if (lines >= 4) break;
    }
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    // Readable, and incomplete.
    const Table partial = read_table(out, "points");
    CHECK(partial.rows < 16);
    CHECK(sh(bin + " sweep " + cfg + " --out " + out + " -q 2>/dev/null") == 2);  // refuses without --resume
    FILE* p = popen((bin + " sweep " + cfg + " --out " + out + " --resume").c_str(), "r");
    char buf[512] = {0};
    std::string said;
    while (fgets(buf, sizeof buf, p)) said += buf;
    CHECK(pclose(p) == 0);
    const auto pos = said.find("computed now");
    REQUIRE(pos != std::string::npos);
    const int computed = std::stoi(said.substr(said.rfind('(', pos) + 1));
    MESSAGE("resume computed " << computed << " of 16 points");
    CHECK(computed < 16);
    CHECK(computed > 0);
    CHECK_FALSE(fs::exists(out + ".journal"));
    REQUIRE(sh(bin + " sweep " + cfg + " --out " + ref + " --force -q") == 0);
    CHECK(table_text(out) == table_text(ref));
}

TEST_CASE("a point that fails numerically is recorded with its reason and the sweep goes on") {
    // A set from the randomised stress test on which 1 us RK4 steps are unstable (a 52 um
    // clearance, a film 800 times as viscous as water: its damping rate times dt is about 15):
    // the state runs away until the wall balance has no root, and the reason names the step.
    // Beside it a sound one. (The adaptive scheme gets through it by shortening its steps.)
    json j = json::parse(R"({"base": {"support": {"clearance_m": 5.23781e-05, "K_N_per_m": 204819, "beta_s_per_m": 1.136,
        "length_over_diameter": 1.864, "friction": {"mu0": 0.5231}}, "fluid": {"density_kg_per_m3": 16.0301},
        "initial": {"y_m": 3.7605793e-05, "z_m": -6.2846913e-06, "vy_m_per_s": -0.115141, "vz_m_per_s": 0.346706},
        "excitation": [{"direction": "y", "amplitude_N": 115.989, "frequency_Hz": 64.3223, "phase_rad": 4.15587},
                       {"direction": "z", "amplitude_N": 58.3363, "frequency_Hz": 130.304, "phase_rad": 1.18748}],
        "integration": {"scheme": "rk4_added_mass", "dt_s": 1e-06, "duration_s": 0.001}},
      "axes": [{"path": "/fluid/viscosity_Pa_s", "values": [0.001, 0.805246]}],
      "analyses": {"transient": {}}})");
    const std::string cfg = write_config("fail.json", j), out = sweep_scratch("fail.h5").string();
    // The table is written whole; the exit code says that a point failed.
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q 2>/dev/null") == 1);
    const Table t = read_table(out, "points");
    REQUIRE(t.rows == 2);
    const int s = t.index("status"), why = t.index("failure");
    CHECK(t.strings[s][0] == "ok");
    CHECK(t.strings[s][1] == "failed");
    CHECK(t.strings[why][1].find("fixed step is unstable") != std::string::npos);
}

TEST_CASE("query: filters, selects, sorts; bad columns and expressions exit 2") {
    const std::string cfg = write_config("query.json", small_sweep()), out = sweep_scratch("query.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q") == 0);
    const std::string csv = sweep_scratch("q.csv").string();
    REQUIRE(sh(binary() + " query " + out + " --where \"K_N_per_m >= 1e7 and mu0 > 0.3\" --select point_id,K_N_per_m " +
               "--sort -K_N_per_m --format csv > " + csv) == 0);
    auto lines = [&] {
        std::ifstream in(csv);
        std::vector<std::string> v;
        for (std::string l; std::getline(in, l);) v.push_back(l);
        return v;
    };
    CHECK(lines() == std::vector<std::string>{"point_id,K_N_per_m", "5,100000000", "3,10000000"});
    // Exact: every double of the CSV and the JSON reads back to the table's bits; integers stay
    // integers, keys in column order.
    const Table t = read_table(out, "points");
    const std::size_t wear = static_cast<std::size_t>(t.index("wear_work_rate_W"));
    REQUIRE(sh(binary() + " query " + out + " --select wear_work_rate_W --format csv > " + csv) == 0);
    const std::vector<std::string> wears = lines();
    REQUIRE(wears.size() == t.rows + 1);
    for (std::size_t r = 0; r < t.rows; ++r) CHECK(std::stod(wears[r + 1]) == t.numbers[wear][r]);
    const std::string js = sweep_scratch("q.json").string();
    REQUIRE(sh(binary() + " query " + out + " --format json > " + js) == 0);
    const json rows = read_json_file(js);
    REQUIRE(rows.size() == t.rows);
    CHECK(rows[0]["point_id"].is_number_integer());
    CHECK(rows[2]["wear_work_rate_W"].get<double>() == t.numbers[wear][2]);
    std::ifstream raw(js);
    std::string text((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
    CHECK(text.rfind("[{\"point_id\":0,\"tube_index\":0,", 0) == 0);  // column order, integers as integers
    // "=" is an assignment in muparser (every row would pass): refused with a hint.
    CHECK(sh(binary() + " query " + out + " --where \"point_id=1\" 2>/dev/null") == 2);
    // String columns compare with a quoted text; and/or/not in any case.
    REQUIRE(sh(binary() + " query " + out + " --where 'status == \"ok\" AND NOT (point_id < 4)' --select point_id --format csv > " + csv) == 0);
    CHECK(lines() == std::vector<std::string>{"point_id", "4", "5"});
    CHECK(sh(binary() + " query " + out + " --where 'K_N_per_m == \"x\"' 2>/dev/null") == 2);
    // Anything but a results file is bad input, and a FIFO does not hang.
    CHECK(sh(binary() + " query " + test::source_path("configs/case1.json") + " 2>/dev/null") == 2);
    const std::string fifo = sweep_scratch("fifo").string();
    std::filesystem::remove(fifo);
    REQUIRE(sh("mkfifo " + fifo) == 0);
    CHECK(sh("timeout 10 " + binary() + " query " + fifo + " 2>/dev/null") == 2);
    CHECK(sh(binary() + " query " + out + " --where \"zeta > 1\" 2>/dev/null") == 2);
    CHECK(sh(binary() + " query " + out + " --where \"mu0 >> \" 2>/dev/null") == 2);
    CHECK(sh(binary() + " query " + out + " --select nope 2>/dev/null") == 2);
    CHECK(sh(binary() + " query " + out + " --describe > /dev/null") == 0);
}

TEST_CASE("query reads run files and joins a sweep's extra tables with /points; units on request") {
    auto lines = [](const std::string& file) {
        std::ifstream in(file);
        std::vector<std::string> v;
        for (std::string l; std::getline(in, l);) v.push_back(l);
        return v;
    };
    const std::string run = sweep_scratch("query_run.h5").string(), csv = sweep_scratch("qr.csv").string(),
                      summary = sweep_scratch("qr.json").string();
    REQUIRE(sh(binary() + " run " + test::source_path("configs/case1.json") + " --json --force -o " + run +
               " --set '/output/spectrum={\"segment_s\": 0.004, \"sample_rate_Hz\": 100000}' > " + summary) == 0);
    const json s = read_json_file(summary);
    CHECK(s["step_rate"].is_null());  // an adaptive scheme: its error control sets the steps
    CHECK(s["max_displacement_over_clearance"].get<double>() ==
          doctest::Approx(s["max_displacement_m"].get<double>() / 0.19e-3).epsilon(1e-3));
    CHECK(s["max_displacement_over_clearance"].get<double>() > 1.0);  // Case 1 impacts
    CHECK(s["rms_displacement_m"].get<double>() < s["max_displacement_m"].get<double>());
    // One sign convention: the history's Fn is negative in compression, the summary's peak its
    // largest magnitude there.
    const Table history = read_run_table(run, "history");
    const auto& Fn = history.numbers[static_cast<std::size_t>(history.index("Fn"))];
    const double most_compressive = -*std::min_element(Fn.begin(), Fn.end());
    CHECK(most_compressive <= s["max_normal_force_N"].get<double>() * (1 + 1e-12));
    CHECK(most_compressive > 0.9 * s["max_normal_force_N"].get<double>());
    // The history by default: a row per recorded step, the time exact.
    REQUIRE(sh(binary() + " query " + run + " --select t,Fn --format csv --units > " + csv) == 0);
    std::vector<std::string> l = lines(csv);
    REQUIRE(l.size() > 100);
    CHECK(l[0] == "t,Fn");
    CHECK(l[1] == "s,N");
    CHECK(l[2].rfind("0,", 0) == 0);
    // The impacts, as many as the summary's contacts; the supports' row is the summary.
    REQUIRE(sh(binary() + " query " + run + " --table impacts --format csv > " + csv) == 0);
    CHECK(static_cast<int>(lines(csv).size()) - 1 == s["contact_count"].get<int>());
    REQUIRE(sh(binary() + " query " + run + " --table supports --format json > " + csv) == 0);
    const json sup = read_json_file(csv);
    REQUIRE(sup.size() == 1);
    CHECK(sup[0]["max_normal_force_N"].get<double>() == s["max_normal_force_N"].get<double>());
    CHECK(sup[0]["wear_work_rate_W"].get<double>() == s["wear_work_rate_W"].get<double>());
    // The impact peak forces' histogram (20 bins) and the PSD: 400-sample segments, 201 bins.
    const Table bins = read_run_table(run, "impact_forces"), psd = read_run_table(run, "spectrum");
    CHECK(bins.rows == 20);
    double counted = 0;
    for (double c : bins.numbers[static_cast<std::size_t>(bins.index("count"))]) counted += c;
    CHECK(counted == s["contact_count"].get<double>());
    CHECK(psd.rows == 201);
    CHECK(psd.numbers[static_cast<std::size_t>(psd.index("frequency_Hz"))][1] == doctest::Approx(250.0));
    CHECK(sh(binary() + " query " + run + " --table points 2>" + csv) == 2);
    CHECK(lines(csv)[0].find("its tables are: history, impacts, impact_forces, spectrum, supports") != std::string::npos);

    // A sweep's /impacts with the swept parameters it lacks, taken from /points by point_id.
    const std::string cfg = write_config("query_join.json", small_sweep()), out = sweep_scratch("query_join.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q") == 0);
    REQUIRE(sh(binary() + " query " + out + " --table impacts --select point_id,mu0,K_N_per_m,peak_force_N "
                                            "--where 'mu0 > 0.3 and status == \"ok\"' --format csv > " + csv) == 0);
    const Table points = read_table(out, "points"), impacts = read_table(out, "impacts");
    l = lines(csv);
    std::size_t expected = 0;
    for (std::size_t r = 0; r < impacts.rows; ++r) expected += points.numbers[points.index("mu0")][static_cast<std::size_t>(impacts.numbers[0][r])] > 0.3;
    REQUIRE(expected > 0);
    REQUIRE(l.size() == expected + 1);
    for (std::size_t i = 1; i < l.size(); ++i) {
        const auto id = static_cast<std::size_t>(std::stoll(l[i]));
        CHECK(l[i].rfind(fmt::format("{},{},{},", id, points.numbers[points.index("mu0")][id],
                                     points.numbers[points.index("K_N_per_m")][id]), 0) == 0);
    }
    // Its own columns by default; a string column named without quotes says how to quote it.
    REQUIRE(sh(binary() + " query " + out + " --table impacts --format csv --limit 0 > " + csv) == 0);
    CHECK(lines(csv)[0] == "point_id,support_index,start_s,duration_s,peak_force_N,impulse_N_s,impact_velocity_m_per_s");
    CHECK(sh(binary() + " query " + out + " --where 'status == ok' 2> " + csv) == 2);
    CHECK(lines(csv)[0].find("\"status\" is a string column") != std::string::npos);
}

TEST_CASE("error estimates: 2 |m(dt) - m(dt/2)| tracks the true error of Case 1's metrics") {
    json j;
    j["base"] = read_json_file(test::source_path("configs/case1.json"));
    j["base"]["integration"]["scheme"] = "rk4_added_mass";  // the first-order estimate is RK4's
    j["axes"] = {{{"path", "/integration/dt_s"}, {"values", {4e-6, 1e-6, 1.25e-7}}}};
    j["analyses"] = {{"transient", {{"error_estimate", true}}}};
    const SweepPlan plan = parse_sweep_config(j, ".");
    std::vector<json> rows;
    for (const SweepPoint& p : plan.points) rows.push_back(run_point(plan, p).out.row);
    const json& ref = rows.back();  // the finest point is the reference
    auto truth = [&](std::size_t i, const char* metric) {
        return std::abs(rows[i][metric].get<double>() - ref[metric].get<double>());
    };
    // The peak force converges smoothly at first order: the estimate is the error within 2x, and
    // the reference's own is under a fifth of the errors checked.
    for (std::size_t i = 0; i < 2; ++i) {
        const double e = rows[i]["max_normal_force_N_error"].get<double>(), t = truth(i, "max_normal_force_N");
        CAPTURE(i);
        CHECK(e > t / 2);
        CHECK(e < t * 2);
        CHECK(ref["max_normal_force_N_error"].get<double>() < 0.2 * t);
    }
    // The wear work rate jitters by ~1e-3 relative below dt = 1e-6 (stepped-over zone switches,
    // docs/PERFORMANCE.md); at 4 us its first-order error dominates and the estimate holds.
    const double e = rows[0]["wear_work_rate_W_error"].get<double>(), t = truth(0, "wear_work_rate_W");
    CHECK(e > t / 3);
    CHECK(e < t * 3);
}

TEST_CASE("error estimates, adaptive scheme: no second run below the tightest tolerance") {
    json j;
    j["base"] = read_json_file(test::source_path("configs/case1.json"));
    j["axes"] = {{{"path", "/integration/rtol"}, {"values", {1e-9, 1e-10}}}};
    j["analyses"] = {{"transient", {{"error_estimate", true}}}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(j, "."), doctest::Contains("point 1 has rtol 1e-10"), ConfigError);
    j["axes"][0]["values"] = {1e-9};
    CHECK_NOTHROW(parse_sweep_config(j, "."));
}

TEST_CASE("error estimates, adaptive scheme: |m(rtol) - m(rtol/10)| / 0.9 tracks the true error") {
    json j;
    j["base"] = read_json_file(test::source_path("configs/case1.json"));
    j["base"]["integration"]["scheme"] = "dopri5_events";
    j["base"]["integration"]["dt_s"] = 8e-6;
    j["axes"] = {{{"path", "/integration/rtol"}, {"values", {1e-4, 1e-5}}}};
    j["analyses"] = {{"transient", {{"error_estimate", true}}}};
    const SweepPlan plan = parse_sweep_config(j, ".");
    RunSpec tight = plan.points[0].spec;
    tight.integration.rtol = 1e-10;
    const ImpactMetrics ref = run_single(tight).metrics;
    for (const SweepPoint& p : plan.points) {
        const json row = run_point(plan, p).out.row;
        CAPTURE(p.id);
        const double e = row["max_normal_force_N_error"].get<double>();
        const double t = std::abs(row["max_normal_force_N"].get<double>() - ref.max_normal_force_N);
        CHECK(e > t / 2);
        CHECK(e < t * 2);
        const double ew = row["wear_work_rate_W_error"].get<double>();
        const double tw = std::abs(row["wear_work_rate_W"].get<double>() - ref.wear_work_rate_W);
        CHECK(ew > tw / 3);
        CHECK(ew < tw * 3);
    }
}

TEST_CASE("a full disk: exit 1 with a message, the last snapshot readable, the journal resumes") {
    // `ulimit -f` makes writes past a size fail as on a full disk (hxtube ignores SIGXFSZ).
    const std::string cfg = write_config("full.json", small_sweep()), out = sweep_scratch("full.h5").string();
    std::filesystem::remove(out);
    std::filesystem::remove(out + ".journal");
    CHECK(sh("ulimit -f 12; " + binary() + " sweep " + cfg + " --out " + out + " -q 2>/dev/null") == 1);
    // Whatever snapshot reached the disk last is whole (or there is none yet); nothing partial.
    if (std::filesystem::exists(out)) CHECK(read_root_attribute(out, "complete") == "0");
    CHECK(!std::filesystem::exists(out + ".partial"));
    CHECK(sh(binary() + " sweep " + cfg + " --out " + out + " --resume -q") == 0);
    CHECK(read_table(out, "points").rows == 6);
    // A run file: nothing half-written.
    const std::string run = sweep_scratch("full_run.h5").string();
    std::filesystem::remove(run);
    CHECK(sh("ulimit -f 8; " + binary() + " run " + test::source_path("configs/case1.json") + " -o " + run + " > /dev/null 2>&1") == 1);
    CHECK(!std::filesystem::exists(run));
    CHECK(!std::filesystem::exists(run + ".partial"));
}

TEST_CASE("hostile sweep configs: a clear error at the key, never a crash or a wrong table") {
    auto path = [](const json& j) {
        try { parse_sweep_config(j, "."); } catch (const ConfigError& e) { return e.path(); }
        return std::string("(no error)");
    };
    json j = small_sweep();
    j["axes"][1]["values"] = nullptr;
    CHECK(path(j) == "/axes/1/values");
    j = small_sweep();
    j["tubes"] = json::parse(R"([{"name": "a", "sett": {"/support/clearance_m": 1e-4}}])");
    CHECK(path(j) == "/tubes/0/sett");  // a typo no longer drops the parameter set
    j = small_sweep();
    j["axes"][1] = {{"path", "/support/K_N_per_m"}, {"values", {1e7}}};
    CHECK(path(j) == "/axes/1/path");  // the same path twice
    j = small_sweep();
    j["axes"][1]["name"] = "status";
    CHECK(path(j) == "/axes");
    // 65536^4 points: counted without overflow and refused before anything is expanded.
    j = small_sweep();
    j["axes"] = json::array();
    for (const char* p : {"/support/K_N_per_m", "/support/beta_s_per_m", "/support/friction/mu0", "/fluid/viscosity_Pa_s"})
        j["axes"].push_back({{"path", p}, {"start", 0.1}, {"stop", 1.0}, {"num", 65536}});
    CHECK(path(j) == "/axes");
    // A node index beyond int: not taken modulo 2^32.
    const json fe = json::parse(R"({"tube": {"model": "fe", "elements": 20}, "supports": [{"node": 10}],
                                    "output": {"node_histories": [4294967316]}})");
    try {
        parse_run_config(fe);
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK(e.path() == "/output/node_histories");
    }
}

namespace {
std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("--resume never writes onto another sweep's results, and a complete sweep is a no-op") {
    const std::string a = write_config("fp_a.json", small_sweep()), victim = sweep_scratch("victim.h5").string();
    REQUIRE(sh(binary() + " sweep " + a + " --out " + victim + " --force -q") == 0);
    const std::string before = file_bytes(victim);
    json other = small_sweep();
    other["axes"][1]["values"] = {0.2, 0.5};
    const std::string b = write_config("fp_b.json", other);
    CHECK(sh(binary() + " sweep " + b + " --out " + victim + " --resume -q 2>/dev/null") == 2);
    CHECK(file_bytes(victim) == before);
    // The same sweep, complete: nothing is computed again.
    CHECK(sh(binary() + " sweep " + a + " --out " + victim + " --resume -q > /dev/null") == 0);
    CHECK(file_bytes(victim) == before);
    // A new description or 2 written as 2.0 is not a change of the sweep.
    json same = small_sweep();
    same["description"] = "the same sweep, described";
    same["axes"][0]["num"] = 3.0;
    same["axes"][0]["start"] = 1000000;
    CHECK(sh(binary() + " sweep " + write_config("fp_c.json", same) + " --out " + victim + " --resume -q > /dev/null") == 0);
    CHECK(file_bytes(victim) == before);
}

TEST_CASE("a damaged journal is not trusted: bad lines are computed again, foreign ids ignored") {
    const std::string cfg = write_config("jr.json", small_sweep()), out = sweep_scratch("jr.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q") == 0);
    const std::string reference = table_text(out);
    // A journal as an interrupted run leaves it, then damaged: one line's number changed (its
    // checksum no longer matches), one line with an id beyond the sweep, one cut short.
    const SweepPlan plan = parse_sweep_config(small_sweep(), ".");
    const std::string journal = out + ".journal";
    {
        Journal j(journal, plan.config_hash, plan.points.size(), false);
        for (std::int64_t id : {0, 1, 2}) j.append(run_point(plan, plan.points[static_cast<std::size_t>(id)]));
        PointResult far = run_point(plan, plan.points[3]);
        far.id = 999;
        j.append(far);
    }
    std::string text = file_bytes(journal);
    const std::size_t at = text.find("\"max_normal_force_N\":") + 21;
    text[at] = text[at] == '9' ? '8' : '9';  // one digit of point 0's peak force
    text += "{\"id\": 4, \"row\":";        // a line a kill cut short
    std::ofstream(journal, std::ios::binary) << text;
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --resume -q") == 0);
    CHECK(table_text(out) == reference);
    CHECK(!std::filesystem::exists(journal));
    // An empty journal (killed before its header was written) resumes, and a second resume
    // still knows the sweep.
    std::ofstream(journal).close();
    std::filesystem::remove(out);
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --resume -q") == 0);
    CHECK(table_text(out) == reference);
}

TEST_CASE("an output that cannot be written is bad input, found before any work") {
    const std::string run = binary() + " run " + test::source_path("configs/case1.json");
    CHECK(sh(run + " -o /nonexistent/x.h5 2>/dev/null") == 2);
    // run replaces an existing file only with --force, as sweep does: the old file untouched.
    const std::string kept = sweep_scratch("kept.h5").string();
    std::ofstream(kept) << "an earlier result";
    CHECK(sh(run + " -o " + kept + " > /dev/null 2>&1") == 2);
    CHECK(file_bytes(kept) == "an earlier result");
    CHECK(sh(run + " -o " + kept + " --force > /dev/null") == 0);
    CHECK(file_bytes(kept) != "an earlier result");
    CHECK(sh(run + " -o '' 2>/dev/null") == 2);
    const std::string cfg = write_config("outcheck.json", small_sweep());
    CHECK(sh(binary() + " sweep " + cfg + " --out '' -q 2>/dev/null") == 2);
    CHECK(sh(binary() + " sweep " + cfg + " --out /nonexistent/x.h5 -q 2>/dev/null") == 2);
    CHECK(!std::filesystem::exists(sweep_scratch("outcheck.h5")));
}

TEST_CASE("validate takes sweep configs too: every point checked, the count printed, nothing run") {
    const std::string cfg = write_config("validate.json", small_sweep()), said = sweep_scratch("validate.txt").string();
    REQUIRE(sh(binary() + " validate " + cfg + " > " + said) == 0);
    std::ifstream in(said);
    std::string line;
    std::getline(in, line);
    CHECK(line.find("valid sweep config, 6 points") != std::string::npos);
    json bad = small_sweep();
    bad["axes"][0] = {{"path", "/support/clearance_m"}, {"values", {1e-4, -1e-4}}};
    CHECK(sh(binary() + " validate " + write_config("validate_bad.json", bad) + " 2>/dev/null") == 2);
    CHECK(!std::filesystem::exists(sweep_scratch("validate.h5")));
}

TEST_CASE("unbounded work is refused before any work: points x steps against a cap a flag raises") {
    // 6 points of 0.005 s at the adaptive scheme's largest step, 8 us: 625 steps each at least.
    const SweepPlan plan = parse_sweep_config(small_sweep(), ".");
    CHECK(plan.planned_steps == test::approx(6 * 625));
    CHECK_THROWS_AS(parse_sweep_config(small_sweep(), ".", 6 * 625 - 1), ConfigError);
    // A stepped sine over [1e-300, 1e300] Hz, or 1e7 cycles at each of 1e5 frequencies.
    json fr = json::parse(R"({"base": {"excitation": [{"amplitude_N": 0.3, "frequency_Hz": 80}]},
                             "analyses": {"frequency_response": {}}})");
    CHECK(parse_sweep_config(fr, ".").planned_steps < 1e10);
    fr["analyses"]["frequency_response"]["band_Hz"] = {1e-300, 1e300};
    CHECK_THROWS_AS(parse_sweep_config(fr, "."), ConfigError);
    fr["analyses"]["frequency_response"] = {{"num", 100000}, {"refine_levels", 20}, {"max_cycles", 10000000}};
    CHECK_THROWS_AS(parse_sweep_config(fr, "."), ConfigError);
    // A run: a duration of 1e12 s, a step of 5e-324 s (no int64 overflow to 0 steps "ok"), and a
    // history that would not fit in memory; each exit 2 at once, with nothing written.
    const std::string run = binary() + " run " + test::source_path("configs/case1.json") + " -o " +
                            sweep_scratch("cap.h5").string() + " ";
    CHECK(sh(run + "--set /integration/duration_s=1e12 2>/dev/null") == 2);
    CHECK(sh(run + "--set /integration/scheme=rk4_added_mass --set /integration/dt_s=5e-324 2>/dev/null") == 2);
    CHECK(sh(run + "--set /integration/duration_s=1000 --set /output/history_every=1 --max-steps 1e9 2>/dev/null") == 2);
    CHECK(!fs::exists(sweep_scratch("cap.h5")));
    // Past the cap, the engine itself never reports uncountable steps as a finished run.
    RunSpec tiny = parse_run_config(json::parse(R"({"integration": {"scheme": "rk4_added_mass", "dt_s": 5e-324}})")).spec;
    tiny.keep_history = false;
    CHECK(run_single(tiny).integration.status == StepStatus::step_limit);
    const std::string cfg = write_config("cap.json", small_sweep());
    fs::remove(sweep_scratch("cap_sweep.h5"));
    CHECK(sh(binary() + " sweep " + cfg + " --out " + sweep_scratch("cap_sweep.h5").string() + " --max-steps 100 -q 2>/dev/null") == 2);
    CHECK(!fs::exists(sweep_scratch("cap_sweep.h5")));
    CHECK(sh(binary() + " sweep " + cfg + " --out " + sweep_scratch("cap_sweep.h5").string() + " --max-steps 1e4 -q --force") == 0);
}

TEST_CASE("sweep --set overrides a key of the sweep config, and a bad one names it") {
    const std::string cfg = write_config("set.json", small_sweep()), out = sweep_scratch("set.h5").string();
    REQUIRE(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q --set /base/support/clearance_m=2e-4") == 0);
    const json resolved = json::parse(read_root_attribute(out, "config_json"));
    CHECK(resolved["base"]["support"]["clearance_m"].get<double>() == 2e-4);
    CHECK(sh(binary() + " sweep " + cfg + " --out " + out + " --force -q --set /base/support/clearance_m=-1 2>/dev/null") == 2);

    // The same with the base in a base_config file: --set and --merge reach it, and validate
    // takes both as run and sweep do.
    json by_file = small_sweep();
    std::ofstream(sweep_scratch("set_base.json")) << by_file["base"].dump();
    by_file.erase("base");
    by_file["base_config"] = "set_base.json";
    const std::string cfg2 = write_config("set_by_file.json", by_file);
    std::ofstream(sweep_scratch("set_fragment.json")) << R"({"film": {"model": "short"}})";
    const std::string merge = " --merge " + sweep_scratch("set_fragment.json").string();
    REQUIRE(sh(binary() + " sweep " + cfg2 + " --out " + out + " --force -q --set /base/support/clearance_m=2e-4" + merge) == 0);
    const json by_file_resolved = json::parse(read_root_attribute(out, "config_json"));
    CHECK(by_file_resolved["base"]["support"]["clearance_m"].get<double>() == 2e-4);
    CHECK(by_file_resolved["base"]["film"]["model"] == "short");
    CHECK(by_file_resolved["base"]["initial"]["vz_m_per_s"].get<double>() == 0.34);  // the file's
    CHECK(sh(binary() + " validate " + cfg2 + merge + " --set /base/support/clearance_m=2e-4 > /dev/null") == 0);
    CHECK(sh(binary() + " validate " + cfg2 + " --set /base/support/clearance_m=-1 2>/dev/null") == 2);
    CHECK(sh(binary() + " validate " + test::source_path("configs/case1.json") + " --set /support/clearance_m=-1 2>/dev/null") == 2);
    by_file["base_config"] = "no_such_base.json";
    CHECK_THROWS_WITH_AS(parse_sweep_config(by_file, sweep_scratch("").string()),
                         doctest::Contains("config error at /base_config: cannot read"), ConfigError);
}

TEST_CASE("hostile documents: deep nesting, a device file, a huge file are config errors") {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    CHECK_THROWS_AS(parse_json_text("{\"tube\": " + deep + "}", "deep"), ConfigError);
    CHECK(parse_json_or_discarded(deep).is_discarded());
    CHECK_THROWS_AS(read_json_file("/dev/zero"), ConfigError);
    const fs::path big = sweep_scratch("big.json");
    std::ofstream(big) << "{}";
    fs::resize_file(big, kMaxConfigBytes + 1);  // sparse: no disk used
    CHECK_THROWS_AS(read_json_file(big.string()), ConfigError);
    // Through the CLI: exit 2, no signal.
    std::ofstream(sweep_scratch("deep.json")) << "{\"tube\": " << deep << "}";
    CHECK(sh(binary() + " run " + sweep_scratch("deep.json").string() + " -o " + sweep_scratch("deep.h5").string() + " 2>/dev/null") == 2);
    std::ofstream(sweep_scratch("device.json")) << R"({"base_config": "/dev/zero", "analyses": {"transient": {}}})";
    CHECK(sh(binary() + " sweep " + sweep_scratch("device.json").string() + " --out " + sweep_scratch("device.h5").string() + " -q 2>/dev/null") == 2);
}

TEST_CASE("a config of the other kind, a misspelt analysis and a missing base file: each error says what it is") {
    const json sweep = read_json_file(test::source_path("configs/fig7.json"));
    const json run = read_json_file(test::source_path("configs/case1.json"));
    // A sweep config where a run config is expected names the command that takes it.
    CHECK_THROWS_WITH_AS(parse_run_config(sweep), doctest::Contains("`hxtube sweep`"), ConfigError);
    // ... and a run config where a sweep config is expected.
    CHECK_THROWS_WITH_AS(parse_sweep_config(run, "."), doctest::Contains("`hxtube run`"), ConfigError);
    json misspelt = sweep;
    misspelt["analyses"] = {{"frequency_responce", misspelt["analyses"]["frequency_response"]}};
    CHECK_THROWS_WITH_AS(parse_sweep_config(misspelt, "."), doctest::Contains("did you mean \"frequency_response\""),
                         ConfigError);
    json missing = sweep;
    missing.erase("base");
    missing["base_config"] = "no_such_base.json";
    CHECK_THROWS_WITH_AS(parse_sweep_config(missing, "."), doctest::Contains("no_such_base.json: no such file"), ConfigError);
}
