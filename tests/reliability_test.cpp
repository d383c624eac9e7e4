// The reliability suite (issue 11, docs/RELIABILITY.md "Faults and hostile input"): inputs are
// generated, not listed. Config mutants, damaged and foreign results files and journals,
// hostile --where strings, a full disk and kill -9 at random moments, each asserting what a
// user relies on: no signal, no hang, exit 2 naming the key for bad input with nothing written,
// exit 1 for I/O failure with the last good file whole, and never a wrong table.
// HXTUBE_RELIABILITY_N scales the mutant counts (1000 each by default).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "h5.hpp"
#include "run/sweep_config.hpp"
#include "storage/results_file.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;
namespace fs = std::filesystem;
using test::Ended;
using test::spawn;

namespace {

fs::path reliability_scratch(const std::string& name) { return test::scratch_in("hxtube_reliability_test", name); }
using test::binary;
using test::small_sweep;

int mutant_count() {
    const char* n = std::getenv("HXTUBE_RELIABILITY_N");
    return n ? std::max(1, std::atoi(n)) : 1000;
}

// Cases that start a process each: a fifth of them under the sanitizers (test::sanitized).
int process_cases(int n) { return test::sanitized() ? std::max(2, n / 5) : n; }

// Every location in a document: objects, arrays and leaves, as JSON pointers.
void locations(const json& j, const std::string& at, std::vector<std::string>& out) {
    out.push_back(at);
    if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it) locations(it.value(), at + "/" + it.key(), out);
    else if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i) locations(j[i], at + "/" + std::to_string(i), out);
}

// One to three random edits of the kinds a typo, a bad tool or a hostile user makes.
json mutate(json doc, std::mt19937_64& rng) {
    static const std::vector<json> hostile{nullptr, true, "x", "", json::array(), json::object(), 0, -1, 0.5,
                                           1e308, -1e308, 1e-320, 4294967316LL, -0.0, 1e6, 1e-9, "1e-3",
                                           json::array({1, 2}), 9007199254740993LL};
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
        std::vector<std::string> where;
        locations(doc, "", where);
        const std::string at = where[rng() % where.size()];
        const json::json_pointer p(at);
        json& v = doc[p];
        switch (rng() % 6) {
            case 0: v = hostile[rng() % hostile.size()]; break;
            case 1:  // scale a number by orders of magnitude, or negate it
                if (v.is_number()) v = v.get<double>() * std::array{-1.0, 1e3, 1e-3, 1e12, 0.0}[rng() % 5];
                else v = hostile[rng() % hostile.size()];
                break;
            case 2:  // delete
                if (!p.empty()) doc[p.parent_pointer()].is_object() ? (void)doc[p.parent_pointer()].erase(p.back())
                                                                   : (void)(v = nullptr);
                break;
            case 3:  // a typo in a key
                if (!p.empty() && doc[p.parent_pointer()].is_object() && p.back().size() > 1) {
                    json moved = v;
                    json& parent = doc[p.parent_pointer()];
                    parent.erase(p.back());
                    parent[p.back().substr(0, p.back().size() - 1)] = moved;
                }
                break;
            case 4:  // an unknown key
                if (v.is_object()) v["unknown_key"] = 1;
                else v = json::array({v});
                break;
            default:  // a value moved from elsewhere in the document
                v = doc[json::json_pointer(where[rng() % where.size()])];
                break;
        }
    }
    return doc;
}

// A ConfigError names a key: its message carries the path it reports.
bool names_its_key(const ConfigError& e) { return !e.path().empty() && std::string(e.what()).find(e.path()) != std::string::npos; }

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// CSV text without its wall_time_s column (the one cell that differs between two runs).
std::string without_wall_time(const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    int drop = -1;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            if (c == ',' && !quoted) cells.emplace_back();
            else cells.back() += c;
        }
        if (drop < 0)
            for (std::size_t i = 0; i < cells.size(); ++i)
                if (cells[i] == "wall_time_s") drop = static_cast<int>(i);
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (static_cast<int>(i) != drop) out += cells[i] + ",";
        out += "\n";
    }
    return out;
}

// Every table of a results file as CSV, or the exit of the first query that did not exit 0.
struct Dump {
    Ended ended;
    std::string text;
};
Dump dump(const std::string& file, const std::vector<std::string>& tables) {
    Dump d;
    const std::string out = reliability_scratch("dump.txt").string();
    for (const std::string& t : tables) {
        d.ended = spawn({binary(), "query", file, "--table", t, "--format", "csv"}, out, std::chrono::seconds(20));
        if (!d.ended.exited() || d.ended.code != 0) return d;
        d.text += without_wall_time(slurp(out));
    }
    return d;
}

// Parses a mutant into `family`'s counts: a ConfigError must name its key, any other
// exception fails; `valid` runs on what parsed and returns its family.
template <class Parse, class Valid>
void classify(const json& doc, std::map<std::string, int>& family, Parse&& parse, Valid&& valid) {
    try {
        auto parsed = parse(doc);
        ++family[valid(parsed)];
    } catch (const ConfigError& e) {
        CHECK_MESSAGE(names_its_key(e), e.path() << " | " << std::string(e.what()));
        ++family["ConfigError naming the key"];
    } catch (const std::exception& e) {
        FAIL_CHECK("not a ConfigError: " << std::string(e.what()) << " for " << doc.dump());
    }
}

}  // namespace

TEST_CASE("run config mutants: each is valid or a ConfigError naming its key, and the valid ones run") {
    std::mt19937_64 rng(11);
    std::vector<json> bases;
    for (const char* c : {"case1.json", "case2.json", "case3.json", "case1_6dof.json"})
        bases.push_back(parse_run_config(read_json_file(test::source_path(std::string("configs/") + c))).resolved);
    std::map<std::string, int> family;
    const int n = mutant_count();
    for (int i = 0; i < n; ++i) {
        const json doc = mutate(bases[static_cast<std::size_t>(i) % bases.size()], rng);
        classify(doc, family, parse_run_config, [&](RunConfig& rc) -> std::string {
            // Valid: run a little of it (the steps the settings plan, bounded), no history.
            rc.spec.keep_history = false;
            rc.spec.integration.duration_s = std::min(rc.spec.integration.duration_s, 2e-3);
            if (planned_steps(rc.spec.integration) > 2e5) return "valid, over the test's work bound";
            const RunResult r = run_single(rc.spec);
            if (!r.ok()) return "valid, failed numerically with a reason";
            CHECK_MESSAGE(std::isfinite(r.metrics.max_normal_force_N), doc.dump());
            return "valid, ran ok";
        });
    }
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
    // Through the CLI, a sample: exit 0, 1 or 2, never a signal or a hang; 2 writes nothing.
    for (int i = 0; i < process_cases(40); ++i) {
        json doc = mutate(bases[0], rng);
        if (doc.is_object() && doc.contains("integration") && doc["integration"].is_object())
            doc["integration"]["duration_s"] = 1e-3;
        const fs::path cfg = reliability_scratch("mutant.json"), out = reliability_scratch("mutant.h5");
        std::ofstream(cfg) << doc.dump();
        fs::remove(out);
        const Ended e = spawn({binary(), "run", cfg.string(), "-o", out.string()}, "/dev/null", std::chrono::seconds(30));
        REQUIRE_MESSAGE(e.exited(), doc.dump());
        CHECK_MESSAGE((e.code == 0 || e.code == 1 || e.code == 2), doc.dump());
        if (e.code == 2) CHECK_MESSAGE(!fs::exists(out), doc.dump());
        if (e.code == 0) CHECK(H5Fis_hdf5(out.c_str()) > 0);
    }
}

TEST_CASE("sweep config mutants: each is a valid plan or a ConfigError naming its key") {
    std::mt19937_64 rng(12);
    json fr = small_sweep(0.004);
    fr["base"]["excitation"] = json::array({{{"amplitude_N", 0.3}, {"frequency_Hz", 80.0}}});
    fr["base"]["initial"] = {{"y_m", 0.0}, {"vz_m_per_s", 0.0}};
    fr["analyses"] = {{"frequency_response", {{"band_Hz", {75.0, 95.0}}}}, {"transient", {{"error_estimate", true}}}};
    fr["tubes"] = json::parse(R"([{"name": "a", "set": {"/support/clearance_m": 2e-4}}, {"set": {"/fluid/viscosity_Pa_s": 1e-3}}])");
    const std::vector<json> bases{small_sweep(0.004), fr};
    std::map<std::string, int> family;
    const int n = mutant_count();
    for (int i = 0; i < n; ++i) {
        const json doc = mutate(bases[static_cast<std::size_t>(i) % bases.size()], rng);
        classify(doc, family, [](const json& d) { return parse_sweep_config(d, "."); }, [](const SweepPlan& plan) {
            CHECK(plan.points.size() >= 1);
            CHECK(plan.planned_steps <= kDefaultMaxPlannedSteps);
            return std::string("valid plan");
        });
    }
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
}

TEST_CASE("damaged and foreign results files: query exits 2 or prints the true table, never a wrong one") {
    const std::string cfg = reliability_scratch("rf.json").string(), good = reliability_scratch("rf.h5").string();
    std::ofstream(cfg) << small_sweep(0.004).dump();
    REQUIRE(spawn({binary(), "sweep", cfg, "--out", good, "--force", "-q"}).code == 0);
    const std::vector<std::string> tables{"points", "impacts"};
    const Dump truth = dump(good, tables);
    REQUIRE(truth.ended.code == 0);
    const std::string bytes = slurp(good);
    std::mt19937_64 rng(13);
    std::map<std::string, int> family;
    const std::string bad = reliability_scratch("damaged.h5").string();
    auto judge = [&](const std::string& kind) {
        const Dump d = dump(bad, tables);
        REQUIRE_MESSAGE(d.ended.exited(), kind << ": signal " << d.ended.signal << (d.ended.hung ? " (hung)" : ""));
        if (d.ended.code == 0) {
            CHECK_MESSAGE(d.text == truth.text, kind << ": a wrong table with exit 0");
            ++family[kind + ": the true table"];
        } else {
            CHECK_MESSAGE(d.ended.code == 2, kind << ": exit " << d.ended.code);
            ++family[kind + ": exit 2"];
        }
    };
    for (int i = 0; i < process_cases(150); ++i) {  // one bit flipped anywhere
        std::string b = bytes;
        b[rng() % b.size()] ^= static_cast<char>(1 << (rng() % 8));
        std::ofstream(bad, std::ios::binary) << b;
        judge("bit flip");
    }
    for (int i = 0; i < process_cases(30); ++i) {  // cut short
        std::ofstream(bad, std::ios::binary) << bytes.substr(0, rng() % bytes.size());
        judge("truncated");
    }
    // Foreign: not HDF5, empty, a directory, and HDF5 files of other programs.
    std::ofstream(bad, std::ios::binary) << "not an HDF5 file\n";
    judge("foreign");
    std::ofstream(bad, std::ios::binary).close();
    judge("foreign");
    const std::string dir = reliability_scratch("a_directory.h5").string();
    fs::create_directories(dir);
    REQUIRE(dump(dir, tables).ended.code == 2);
    auto foreign = [&](auto&& write) {
        {
            h5::Handle f = h5::create_file(bad);
            write(f.get());
        }
        judge("foreign");
    };
    foreign([](hid_t f) { h5::write_column(f, "points", {1.0, 2.0, 3.0}, "m", "a plain array"); });  // a plain array
    foreign([](hid_t f) { h5::create_group(f, "points"); });                         // a group
    foreign([](hid_t f) {                                                            // 2-D, integers
        const hsize_t dims[2] = {3, 2};
        h5::Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
        h5::Handle ds(H5Dcreate2(f, "points", H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    });
    // A table whose chunk is not in the index (a damaged index, or never written): HDF5 reads
    // the fill value, zeros, without an error; the checksums guard only stored chunks. A bit
    // flip in an index entry's offset did this (found when a new column moved the layout).
    foreign([](hid_t f) {
        h5::Handle type(H5Tcreate(H5T_COMPOUND, 16), H5Tclose);
        H5Tinsert(type.get(), "point_id", 0, H5T_STD_I64LE);
        H5Tinsert(type.get(), "x", 8, H5T_IEEE_F64LE);
        const hsize_t rows = 4, chunk = 4;
        h5::Handle space(H5Screate_simple(1, &rows, nullptr), H5Sclose);
        h5::Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        H5Pset_chunk(dcpl.get(), 1, &chunk);
        h5::Handle ds(H5Dcreate2(f, "points", type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    });
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
}

TEST_CASE("damaged and foreign run files: query exits 2 or prints the true table, never a signal or a hang") {
    const std::string run = reliability_scratch("rq.h5").string(), bad = reliability_scratch("rq_damaged.h5").string(),
                      text = reliability_scratch("rq.csv").string();
    REQUIRE(spawn({binary(), "run", test::source_path("configs/case1.json"), "--force", "-o", run, "--set",
                   "/integration/duration_s=0.005"}).code == 0);
    const std::string bytes = slurp(run);
    const std::vector<std::string> tables{"history", "impacts", "impact_forces", "supports"};
    std::map<std::string, std::string> truth;
    for (const std::string& t : tables) {
        REQUIRE(spawn({binary(), "query", run, "--table", t, "--format", "csv"}, text).code == 0);
        truth[t] = slurp(text);
    }
    std::mt19937_64 rng(17);
    std::map<std::string, int> family;
    auto judge = [&](const std::string& kind) {
        for (const std::string& table : tables) {
            const Ended e = spawn({binary(), "query", bad, "--table", table, "--format", "csv"}, text, std::chrono::seconds(20));
            REQUIRE_MESSAGE(e.exited(), kind << " /" << table << ": signal " << e.signal << (e.hung ? " (hung)" : ""));
            CHECK_MESSAGE((e.code == 0 || e.code == 2), kind << " /" << table << ": exit " << e.code);
            if (e.code == 0) CHECK_MESSAGE(slurp(text) == truth[table], kind << " /" << table << ": a wrong table with exit 0");
            ++family[fmt::format("{}: {}", kind, e.code == 0 ? "the true table" : "exit 2")];
        }
    };
    for (int i = 0; i < process_cases(60); ++i) {
        std::string b = bytes;
        b[rng() % b.size()] ^= static_cast<char>(1 << (rng() % 8));
        std::ofstream(bad, std::ios::binary) << b;
        judge("bit flip");
    }
    for (int i = 0; i < process_cases(10); ++i) {
        std::ofstream(bad, std::ios::binary) << bytes.substr(0, rng() % bytes.size());
        judge("truncated");
    }
    // A run file's shape with a support group that is not named by an index.
    {
        h5::Handle f = h5::create_file(bad);
        h5::write_attribute(f.get(), "summary_json", std::string("{}"));
        h5::Handle all = h5::create_group(f.get(), "supports");
        h5::create_group(all.get(), "not_an_index");
    }
    judge("foreign");
    CHECK(family["foreign: exit 2"] == 4);
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
}

TEST_CASE("damaged journals, a full disk, kill -9 at random moments: the final table is always the true one") {
    json j = small_sweep(0.004);
    j["base"]["integration"]["duration_s"] = 0.03;  // points of some tens of ms
    j["axes"][0]["num"] = 5;
    const std::string cfg = reliability_scratch("jk.json").string(), ref = reliability_scratch("jk_ref.h5").string(), out = reliability_scratch("jk.h5").string();
    std::ofstream(cfg) << j.dump();
    REQUIRE(spawn({binary(), "sweep", cfg, "--out", ref, "--force", "-q"}).code == 0);
    const Dump truth = dump(ref, {"points", "impacts"});
    auto resume_gives_truth = [&](const std::string& kind) {
        const Ended e = spawn({binary(), "sweep", cfg, "--out", out, "--resume", "-q"});
        REQUIRE_MESSAGE(e.exited(), kind);
        CHECK_MESSAGE(e.code == 0, kind);
        CHECK_MESSAGE(dump(out, {"points", "impacts"}).text == truth.text, kind);
        CHECK(!fs::exists(out + ".journal"));
    };
    auto clean = [&] {
        for (const char* ext : {"", ".journal", ".partial", ".lock"}) fs::remove(out + ext);
    };
    std::mt19937_64 rng(14);
    std::map<std::string, int> family;

    // kill -9 after a random delay, the journal it left damaged in a random way, then resumed.
    for (int trial = 0; trial < process_cases(20); ++trial) {
        clean();
        const int delay_ms = 20 + static_cast<int>(rng() % 400);
        spawn({binary(), "sweep", cfg, "--out", out, "-q", "--threads", std::to_string(1 + trial % 2)}, "/dev/null",
              std::chrono::milliseconds(delay_ms));
        std::string text = fs::exists(out + ".journal") ? slurp(out + ".journal") : "";
        if (text.empty()) { ++family["journal: finished before the kill, or nothing journaled"]; continue; }
        switch (trial % 4) {
            case 0: text[rng() % text.size()] ^= static_cast<char>(1 << (rng() % 8)); break;
            case 1: text.resize(rng() % text.size()); break;
            case 2: text += text.substr(text.find('\n') + 1); break;  // lines twice
            default: text.insert(rng() % text.size(), "garbage\n"); break;
        }
        std::ofstream(out + ".journal", std::ios::binary) << text;
        const Ended e = spawn({binary(), "sweep", cfg, "--out", out, "--resume", "-q"});
        REQUIRE(e.exited());
        ++family[e.code == 2 ? "journal damaged in its header: exit 2, then --force" : "journal damaged: resumed"];
        if (e.code == 2) {
            // A damaged header: the journal is another sweep's now; it says so and starts over on --force.
            CHECK(spawn({binary(), "sweep", cfg, "--out", out, "--force", "-q"}).code == 0);
            CHECK(dump(out, {"points", "impacts"}).text == truth.text);
        } else {
            CHECK(e.code == 0);
            CHECK(dump(out, {"points", "impacts"}).text == truth.text);
        }
    }

    // A full disk at a random size (ulimit -f, in 512-byte blocks): exit 1, the file on disk
    // absent or whole, and --resume finishes it.
    for (int trial = 0; trial < process_cases(6); ++trial) {
        clean();
        const int blocks = 4 + static_cast<int>(rng() % 60);
        const Ended e = spawn({"sh", "-c", fmt::format("ulimit -f {}; exec {} sweep {} --out {} -q --snapshot-interval 0",
                                                       blocks, binary(), cfg, out)});
        REQUIRE(e.exited());
        CHECK((e.code == 1 || e.code == 0));
        ++family[e.code == 1 ? "disk full: exit 1" : "disk full: enough room"];
        if (fs::exists(out)) CHECK(dump(out, {"points"}).ended.code == 0);
        resume_gives_truth(fmt::format("disk full at {} blocks", blocks));
    }

    // kill -9 at a random moment, with one or two threads, or two ranks.
    for (int trial = 0; trial < process_cases(9); ++trial) {
        clean();
        const auto delay = std::chrono::milliseconds(rng() % 600);
        std::vector<std::string> args{binary(), "sweep", cfg, "--out", out, "-q", "--snapshot-interval", "0.02"};
        if (trial % 3 == 2) {
            args.insert(args.begin(), {"mpirun", "--oversubscribe", "-n", "2"});
            args.insert(args.end(), {"--threads", "1"});
        } else {
            args.insert(args.end(), {"--threads", std::to_string(1 + trial % 3)});
        }
        const Ended e = spawn(args, "/dev/null", delay);
        ++family[e.hung ? "kill -9 mid-sweep" : "kill -9 after the sweep ended"];
        // Ranks orphaned by a killed mpirun die with it (PR_SET_PDEATHSIG); the lock is free at once.
        for (int i = 0; i < 200 && fs::exists(out + ".lock"); ++i) {
            if (spawn({"flock", "-n", out + ".lock", "true"}).code == 0) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        if (fs::exists(out)) CHECK(dump(out, {"points"}).ended.code == 0);
        resume_gives_truth(fmt::format("kill -9 after {} ms{}", delay.count(), trial % 3 == 2 ? " under mpirun" : ""));
    }
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
}

TEST_CASE("SIGINT and SIGTERM at random moments: every journalled point in the file, the lock gone, --resume exact") {
    // Points of about 0.1 s; under mpirun of 0.3 s, as mpirun passes a signal on to the ranks
    // about a second after it has it.
    struct Sweep {
        std::string cfg;
        Dump truth;
    };
    auto make = [](const std::string& name, double duration_s) {
        json j = small_sweep(duration_s);
        j["axes"][0]["num"] = 5;
        Sweep s{reliability_scratch(name + ".json").string(), {}};
        std::ofstream(s.cfg) << j.dump();
        const std::string ref = reliability_scratch(name + "_ref.h5").string();
        REQUIRE(spawn({binary(), "sweep", s.cfg, "--out", ref, "--force", "-q"}).code == 0);
        s.truth = dump(ref, {"points", "impacts"});
        return s;
    };
    const Sweep alone = make("sig", 1.0), ranked = make("sig_mpi", 3.0);
    const std::string out = reliability_scratch("sig.h5").string(), log = reliability_scratch("sig.log").string();
    std::mt19937_64 rng(16);
    std::map<std::string, int> family;
    auto trial = [&](const Sweep& sw, bool ranks, int sig, std::chrono::milliseconds delay) {
        for (const char* ext : {"", ".journal", ".partial", ".lock"}) fs::remove(out + ext);
        std::vector<std::string> args{binary(), "sweep", sw.cfg, "--out", out, "-q", "--snapshot-interval", "1000"};
        if (ranks) {
            args.insert(args.begin(), {"mpirun", "--oversubscribe", "-n", "2"});
            args.insert(args.end(), {"--threads", "1"});
        } else {
            args.insert(args.end(), {"--threads", std::to_string(1 + rng() % 2)});
        }
        const Ended e = spawn(args, log, delay, sig);
        const std::string kind = fmt::format("{} after {} ms{}", sig == SIGINT ? "SIGINT" : "SIGTERM", delay.count(),
                                             ranks ? " under mpirun" : "");
        // A signal before the sweep began (the process starting, or mpirun launching its ranks)
        // ends it as the default action does, with nothing written.
        const bool began = fs::exists(out);
        REQUIRE_MESSAGE((e.exited() || (e.signal == sig && !began)), kind << ": signal " << e.signal << (e.hung ? " (hung)" : ""));
        CHECK_MESSAGE(!fs::exists(out + ".lock"), kind);
        if (!began) {
            CHECK_MESSAGE(e.code != 0, kind);
            ++family["signalled before the sweep began"];
        } else if (!fs::exists(out + ".journal")) {
            CHECK_MESSAGE(e.code == 0, kind);
            ++family["finished before the signal"];
        } else {
            // Interrupted: a non-zero exit that says so (mpirun's own is 1), the file holding
            // every journalled point.
            CHECK_MESSAGE(e.code == (ranks ? 1 : 128 + sig), kind);
            CHECK_MESSAGE(slurp(log).find("--resume computes the other") != std::string::npos, kind);
            const std::string journal = slurp(out + ".journal");
            const auto journalled = std::count(journal.begin(), journal.end(), '\n') - 1;  // less the header
            const Dump partial = dump(out, {"points"});
            REQUIRE_MESSAGE(partial.ended.code == 0, kind);
            CHECK_MESSAGE(std::count(partial.text.begin(), partial.text.end(), '\n') - 1 == journalled, kind);
            ++family["interrupted"];
        }
        const Ended resumed = spawn({binary(), "sweep", sw.cfg, "--out", out, "--resume", "-q"});
        REQUIRE_MESSAGE(resumed.exited(), kind);
        CHECK_MESSAGE(resumed.code == 0, kind);
        CHECK_MESSAGE(dump(out, {"points", "impacts"}).text == sw.truth.text, kind);
    };
    for (int i = 0; i < process_cases(6); ++i)
        trial(alone, false, i % 2 == 0 ? SIGINT : SIGTERM, std::chrono::milliseconds(100 + rng() % 600));
    for (int i = 0; i < process_cases(2); ++i)
        trial(ranked, true, i % 2 == 0 ? SIGTERM : SIGINT, std::chrono::milliseconds(300 + rng() % 600));
    for (const auto& [k, v] : family) fmt::print("  {}: {}\n", k, v);
    CHECK(family["interrupted"] > 0);
}

TEST_CASE("hostile --where strings: exit 0 or 2, never a signal or a hang") {
    const std::string cfg = reliability_scratch("where.json").string(), file = reliability_scratch("where.h5").string();
    std::ofstream(cfg) << small_sweep(0.004).dump();
    REQUIRE(spawn({binary(), "sweep", cfg, "--out", file, "--force", "-q"}).code == 0);
    static const std::vector<std::string> tokens{
        "point_id", "K_N_per_m", "status", "failure", "max_normal_force_N", "\"ok\"", "\"", "'", "1", "0", "-1", "1e308",
        "nan", "inf", "==", "!=", "=", "<", ">=", "&&", "||", "!", "and", "OR", "not", "+", "-", "*", "/", "^", "(", ")",
        "?", ":", ",", "sin(", "sum(", "$", "\\", "%s", "\xff", " ", "_pi", "rnd()", ";", "1/0", "a=b", "gap (m)"};
    std::mt19937_64 rng(15);
    std::map<int, int> codes;
    for (int i = 0; i < process_cases(300); ++i) {
        std::string w;
        const int len = i == 0 ? 5000 : 1 + static_cast<int>(rng() % 12);
        for (int k = 0; k < len; ++k) w += tokens[rng() % tokens.size()] + (rng() % 2 ? " " : "");
        const Ended e = spawn({binary(), "query", file, "--where", w}, "/dev/null", std::chrono::seconds(20));
        REQUIRE_MESSAGE(e.exited(), w);
        CHECK_MESSAGE((e.code == 0 || e.code == 2), w);
        ++codes[e.code];
    }
    for (const auto& [k, v] : codes) fmt::print("  exit {}: {}\n", k, v);
}
