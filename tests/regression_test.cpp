// Every shipped config against tables recorded before a refactor (tests/data/regression/): the
// fixed-step schemes must give them bit for bit. The cases run through the command line, so the
// test holds whatever moves inside. Sweeps are cut to a few points and short settings so the
// whole file costs seconds; a case pins its fixed-step scheme so that the default may change,
// and the same cases on the default (adaptive) scheme must agree within the fixed-step tables'
// own error.
//
// Record again (only when a change of the numbers is intended and explained in its commit):
//   HXTUBE_RECORD_REGRESSION=1 build/hxtube_tests --source-file=*regression_test.cpp
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>

#include "config_reader.hpp"
#include "h5.hpp"
#include "storage/results_file.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path regression_scratch(const std::string& name) { return test::scratch_in("hxtube_regression_test", name); }

using test::sh;

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

// A table as JSON: small tables in full (exact doubles), large ones by a hash of their bits;
// wall times left out.
json table_json(const std::string& file, const std::string& name) {
    const Table t = read_table(file, name);
    json out = json::object();
    out["rows"] = t.rows;
    const bool full = t.rows <= 200;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
        const std::string& col = t.columns[c].name;
        if (col == "wall_time_s") continue;
        if (t.is_string(c)) {
            out[col] = t.strings[c];
        } else if (full) {
            json v = json::array();
            for (double x : t.numbers[c]) v.push_back(std::isfinite(x) ? json(x) : json(fmt::format("{}", x)));
            out[col] = v;
        } else {
            out[col] = fmt::format("fnv1a:{:016x}", fnv1a(t.numbers[c].data(), t.numbers[c].size() * sizeof(double)));
        }
    }
    return out;
}

// Hash of every 1-D double dataset below `group` (histories), in name order.
void hash_datasets(hid_t loc, const std::string& path, json& out) {
    H5O_info_t info;
    if (H5Oget_info_by_name2(loc, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return;
    if (info.type == H5O_TYPE_DATASET) {
        h5::Handle ds(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), H5Dclose);
        h5::Handle sp(H5Dget_space(ds.get()), H5Sclose);
        const hssize_t n = H5Sget_simple_extent_npoints(sp.get());
        h5::Handle type(H5Dget_type(ds.get()), H5Tclose);
        if (H5Tget_class(type.get()) == H5T_STRING && H5Tis_variable_str(type.get()) <= 0) {  // text, as stored
            std::vector<char> bytes(static_cast<std::size_t>(n) * H5Tget_size(type.get()));
            if (n > 0) H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
            out[path] = fmt::format("fnv1a:{:016x}", fnv1a(bytes.data(), bytes.size()));
            return;
        }
        if (H5Tget_class(type.get()) != H5T_FLOAT) return;
        std::vector<double> v(static_cast<std::size_t>(n));
        if (n > 0) H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        out[path] = fmt::format("fnv1a:{:016x}", fnv1a(v.data(), v.size() * sizeof(double)));
        return;
    }
    if (info.type != H5O_TYPE_GROUP) return;
    h5::Handle g(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), H5Gclose);
    H5G_info_t gi;
    H5Gget_info(g.get(), &gi);
    std::vector<std::string> names;
    for (hsize_t i = 0; i < gi.nlinks; ++i) {
        char buf[256];
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT);
        names.emplace_back(buf);
    }
    for (const std::string& n : names) hash_datasets(loc, path == "/" ? "/" + n : path + "/" + n, out);
}

struct Case {
    std::string name;
    std::string config;  // under configs/
    bool sweep;
    double dt_s = 1e-6;  // the fixed step the tables were recorded with
};

const Case kCases[] = {
    {"case1", "case1.json", false},         {"case1_6dof", "case1_6dof.json", false},
    {"case2", "case2.json", false},         {"case3", "case3.json", false},
    {"avb_span", "avb_span.json", false},   {"fig6", "fig6.json", true},
    {"fig7", "fig7.json", true},            {"fig10", "fig10.json", true},
    {"fmod_sensitivity", "fmod_sensitivity.json", true, 2.5e-7}, {"multispan", "multispan.json", true, 2e-6},
    {"tiny_points", "bench/tiny_points.json", true}, {"hardening_fold", "hardening_fold.json", true},
};

// The shipped config cut to a few seconds: runs shortened, each axis to its ends, the stepped
// sine to a coarse grid, and the fixed-step scheme named.
json reduced(const Case& c, bool fixed_steps = true) {
    json doc = read_json_file(test::source_path("configs/" + c.config));
    json& run = c.sweep ? doc["base"] : doc;
    if (fixed_steps) {
        run["integration"]["scheme"] = "rk4_added_mass";
        if (!run["integration"].contains("dt_s")) run["integration"]["dt_s"] = c.dt_s;
    }
    if (c.name == "avb_span") run["integration"]["duration_s"] = 0.01;
    if (c.name == "multispan") {
        run["integration"]["duration_s"] = 0.06;
        run["metrics"]["window_start_s"] = 0.01;
    }
    if (c.name == "fig10" || c.name == "fmod_sensitivity") run["integration"]["duration_s"] = 0.01;
    if (!c.sweep) return doc;
    for (json& a : doc["axes"]) {
        if (a.contains("values")) {
            json& v = a["values"];
            if (v.size() > 2) v = json::array({v.front(), v.back()});
        } else {
            a["num"] = std::min<int>(a["num"].get<int>(), 2);
        }
    }
    if (doc["analyses"].contains("frequency_response")) {
        json& fr = doc["analyses"]["frequency_response"];
        fr["num"] = 7;
        if (fr.value("method", "stepped_sine") == "stepped_sine") fr["refine_levels"] = 1;
        fr["max_cycles"] = 60;
    }
    if (doc["analyses"].contains("transient") && c.name == "multispan") doc["analyses"]["transient"]["error_estimate"] = true;
    return doc;
}

// A config (a run or a sweep) through the command line into regression_scratch(name.h5): its tables
// (sweeps), or its summary and the hashes of its datasets (runs).
json run_through_cli(const json& doc, const std::string& name, bool sweep) {
    const fs::path cfg = regression_scratch(name + ".json"), out = regression_scratch(name + ".h5");
    std::ofstream(cfg) << doc.dump(2);
    fs::remove(out);
    json result;
    if (sweep) {
        REQUIRE(sh(fmt::format("{} sweep {} --out {} --force -q --threads 1", HXTUBE_BINARY, cfg.string(), out.string())) == 0);
        h5::Handle f = h5::open_file_read(out.string());
        for (const char* t : {"points", "frequency_response", "impacts", "supports", "model_ratio_history"})
            if (h5::exists(f.get(), t)) result[t] = table_json(out.string(), t);
    } else {
        const fs::path summary = regression_scratch(name + ".summary.json");
        REQUIRE(sh(fmt::format("{} run {} -o {} --json > {}", HXTUBE_BINARY, cfg.string(), out.string(), summary.string())) == 0);
        result["summary"] = read_json_file(summary.string());
        result["summary"].erase("wall_time_s");
        for (json& s : result["summary"].value("supports", json::array())) s.erase("wall_time_s");
        h5::Handle f = h5::open_file_read(out.string());
        json hashes = json::object();
        hash_datasets(f.get(), "/", hashes);
        result["datasets"] = hashes;
    }
    return result;
}

json run_case(const Case& c, bool fixed_steps = true) { return run_through_cli(reduced(c, fixed_steps), c.name, c.sweep); }

// Every recorded value is there, unchanged (objects may have gained keys: new columns).
void check_recorded(const json& now, const json& then, const std::string& where) {
    CAPTURE(where);
    if (then.is_object()) {
        REQUIRE(now.is_object());
        for (auto it = then.begin(); it != then.end(); ++it) {
            REQUIRE_MESSAGE(now.contains(it.key()), it.key());
            check_recorded(now[it.key()], it.value(), where + "/" + it.key());
        }
    } else if (then.is_array() && !then.empty() && then[0].is_object()) {
        REQUIRE(now.is_array());
        REQUIRE(now.size() == then.size());
        for (std::size_t i = 0; i < then.size(); ++i) check_recorded(now[i], then[i], fmt::format("{}/{}", where, i));
    } else {
        CHECK(now == then);
    }
}

std::string recorded_path(const Case& c) { return test::source_path("tests/data/regression/" + c.name + ".json"); }

}  // namespace

// A recording run writes the tables instead of comparing them: the comparison is reported as
// skipped then, the recording otherwise.
const bool kRecording = std::getenv("HXTUBE_RECORD_REGRESSION") != nullptr;

TEST_CASE("every shipped config gives the tables recorded before the refactor, bit for bit (fixed steps)" *
          doctest::skip(kRecording)) {
    for (const Case& c : kCases) {
        CAPTURE(c.name);
        check_recorded(run_case(c), read_json_file(recorded_path(c)), c.name);
    }
}

// A flow whose fluidelastic coefficients are all zero (the damping-and-stiffness model on
// half of the cases, the time-lag model on the others): the load is there, and adds nothing.
json with_zero_fluidelastic_flow(const Case& c, int index) {
    json doc = reduced(c);
    json& run = c.sweep ? doc["base"] : doc;
    json flow = {{"gap_velocity_m_per_s", 3.0}, {"density_kg_per_m3", 1000.0}};
    flow["fluidelastic"] = index % 2 == 0
        ? json{{"model", "damping_stiffness"}, {"reduced_velocity", {0.0, 100.0}}, {"C_d", {0.0, 0.0}}, {"C_k", {0.0, 0.0}}}
        : json{{"model", "time_lag"}, {"C_d", 0.0}, {"C_k", 0.0}, {"mu", 1.0}};
    if (run.value("tube", json::object()).value("model", "2dof") != "fe") flow["loaded_length_m"] = 0.1;
    run["flow"] = flow;
    return doc;
}

TEST_CASE("a fluidelastic load of zero coefficients leaves every shipped config's tables bit for bit" *
          doctest::skip(kRecording)) {
    int index = 0;
    for (const Case& c : kCases) {
        CAPTURE(c.name);
        check_recorded(run_through_cli(with_zero_fluidelastic_flow(c, index++), c.name + "_zero_flow", c.sweep),
                       read_json_file(recorded_path(c)), c.name);
    }
}

TEST_CASE("HXTUBE_RECORD_REGRESSION: every shipped config's tables recorded again (fixed steps)" * doctest::skip(!kRecording)) {
    for (const Case& c : kCases) {
        CAPTURE(c.name);
        fs::create_directories(fs::path(recorded_path(c)).parent_path());
        std::ofstream(recorded_path(c)) << run_case(c).dump(1) << '\n';
    }
}

// The metrics each transient-like case is compared on when it runs on the default scheme, and
// how far apart the two may be, relative to the metric's largest value in the case. The
// recorded tables are 1 us RK4, first order here: measured, its own error is up to 0.9 % in
// the peak forces (Case 2's peak Ft), and 4 % in the model ratio at L/D = 2 (RK4 at 2, 1, 0.5,
// 0.25, 0.125 us gives 2.890, 2.810, 2.760, 2.721, 2.710; dopri5_events at rtol 1e-6 to 1e-10
// gives 2.700 to 2.702), so the tolerance is RK4's error, not the adaptive scheme's. Where a
// case's 1 us RK4 is beyond it the case is recorded at a shorter step: fmod_sensitivity's start
// near the centre under 10 N at L/D = 2 has the model ratio 3.806 at 1 us, 3.342 at 0.25 us,
// 3.250 at 1/16 us, against dopri5_events' 3.2187 (rtol 1e-9).
struct Compared {
    const char* metric;
    double tolerance;
};
const Compared kCompared[] = {{"max_normal_force_N", 0.01},        {"max_tangential_force_N", 0.015},
                              {"wear_work_rate_W", 0.01},          {"contact_time_fraction", 0.01},
                              {"normal_force_at_roughness_entry_N", 0.01}, {"model_ratio_mean", 0.06},
                              {"model_ratio_force_weighted", 0.06}};

// Under the sanitizers (test::sanitized) the bit-for-bit pass alone: this test and the next run
// the same code again, for numbers.
TEST_CASE("every transient-like config on its default scheme agrees with the recorded fixed-step tables within their error" *
          doctest::skip(test::sanitized())) {
    for (const Case& c : kCases) {
        // The stepped sine stays on fixed steps; tiny_points is a scheduler benchmark whose
        // 0.2 ms runs have nothing but a film force of millinewtons, where 1 us RK4 is 30x off.
        if (c.name == "fig6" || c.name == "fig7" || c.name == "tiny_points") continue;
        CAPTURE(c.name);
        const json now = run_case(c, false);
        const json then = read_json_file(recorded_path(c));
        const json& a = c.sweep ? now["points"] : now["summary"];
        const json& b = c.sweep ? then["points"] : then["summary"];
        CHECK(a.value("contact_count", json()) == b.value("contact_count", json()));
        for (const Compared& m : kCompared) {
            if (!b.contains(m.metric)) continue;
            const std::string metric = m.metric;
            CAPTURE(metric);
            const json va = c.sweep ? a[m.metric] : json::array({a[m.metric]});
            const json vb = c.sweep ? b[m.metric] : json::array({b[m.metric]});
            REQUIRE(va.size() == vb.size());
            double scale = 0;
            for (const json& x : vb)
                if (x.is_number()) scale = std::max(scale, std::abs(x.get<double>()));
            for (std::size_t i = 0; i < vb.size(); ++i) {
                CAPTURE(i);
                REQUIRE(va[i].is_number() == vb[i].is_number());
                if (vb[i].is_number()) CHECK(std::abs(va[i].get<double>() - vb[i].get<double>()) <= m.tolerance * scale);
            }
        }
    }
}

TEST_CASE("the resolved config stored in every output runs again as is and gives the identical result" *
          doctest::skip(test::sanitized())) {
    for (const Case& c : kCases) {
        CAPTURE(c.name);
        const json first = run_case(c);
        // run_case left its output at regression_scratch(name.h5); its stored config becomes a new case.
        const std::string first_out = regression_scratch(c.name + ".h5").string();
        const json second = run_through_cli(json::parse(read_root_attribute(first_out, "config_json")), c.name + "_again", c.sweep);
        if (c.sweep)  // and it is the same sweep: the same fingerprint
            CHECK(read_root_attribute(regression_scratch(c.name + "_again.h5").string(), "fingerprint") ==
                  read_root_attribute(first_out, "fingerprint"));
        for (const char* key : {"points", "frequency_response", "impacts", "supports", "model_ratio_history", "summary"})
            if (first.contains(key)) CHECK(second[key] == first[key]);
    }
}
