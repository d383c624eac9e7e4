// Configuration: defaults, the shipped configs, and the errors a user sees.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "run/config_descriptions.hpp"
#include "run/config_schema.hpp"
#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;
using nlohmann::json;

using test::config_error_path;

TEST_CASE("an empty config is the paper's Section 5 tube and support") {
    const RunConfig c = parse_run_config(json::object());
    CHECK(c.spec.support.clearance_m == 0.19e-3);
    CHECK(c.spec.support.K_N_per_m == 16e6);
    CHECK(test::tube_2dof(c.spec).mass_kg == 0.24);
    CHECK(c.resolved["support"]["friction"]["mu0"] == 0.4);
    CHECK(c.resolved["integration"]["scheme"] == "ark4_imex_events");
    CHECK(c.resolved["integration"]["dt_s"] == 8e-6);  // the adaptive scheme's largest step
    // A fixed-step scheme's default step is its own, and it has no tolerance to resolve.
    const RunConfig rk4 = parse_run_config({{"integration", {{"scheme", "rk4_added_mass"}}}});
    CHECK(rk4.spec.integration.dt_s == 1e-6);
    CHECK(!rk4.resolved["integration"].contains("rtol"));
}

TEST_CASE("the shipped configs are valid") {
    for (const char* f : {"configs/case1.json", "configs/case2.json"})
        CHECK_NOTHROW(parse_run_config(read_json_file(test::source_path(f))));
}

TEST_CASE("bad configs name the offending key") {
    CHECK(config_error_path({{"support", {{"clearnce_m", 1e-4}}}}) == "/support/clearnce_m");
    CHECK(config_error_path({{"support", {{"clearance_m", -1e-4}}}}) == "/support/clearance_m");
    CHECK(config_error_path({{"support", {{"clearance_m", 0}}}}) == "/support/clearance_m");
    CHECK(config_error_path({{"support", {{"K_N_per_m", "big"}}}}) == "/support/K_N_per_m");
    CHECK(config_error_path({{"fluid", {{"viscosity_Pa_s", -1e-3}}}}) == "/fluid/viscosity_Pa_s");
    CHECK(config_error_path({{"integration", {{"dt_s", 0}}}}) == "/integration/dt_s");
    CHECK(config_error_path({{"integration", {{"scheme", "euler"}}}}) == "/integration/scheme");
    CHECK(config_error_path({{"initial", {{"y_m", 0.2e-3}}}}) == "/initial/y_m");
    // The last of the four start values bad: read before the state is assigned (the fuzzer's
    // tests/fuzz/corpus/initial-velocity-object-6f2de0ce tripped an Eigen assertion here).
    CHECK(config_error_path({{"initial", {{"vz_m_per_s", {{"y_m", 1e-4}}}}}}) == "/initial/vz_m_per_s");
    CHECK(config_error_path({{"excitation", {{{"direction", "x"}}}}}) == "/excitation/0/direction");
    CHECK(config_error_path({{"tube", 3}}) == "/tube");
    CHECK(config_error_path({{"colour", "red"}}) == "/colour");
}

TEST_CASE("the error message says what was expected and what was given") {
    try {
        parse_run_config({{"support", {{"clearance_m", -1e-4}}}});
        FAIL("no error");
    } catch (const ConfigError& e) {
        const std::string w = e.what();
        CHECK(w.find("/support/clearance_m") != std::string::npos);
        CHECK(w.find("> 0") != std::string::npos);
        CHECK(w.find("-0.0001") != std::string::npos);
    }
}

TEST_CASE("hxtube run on a bad config exits 2 and writes nothing") {
    const auto dir = std::filesystem::temp_directory_path() / "hxtube_config_test";
    std::filesystem::create_directories(dir);
    const auto cfg = dir / "bad.json", out = dir / "bad.h5";
    std::filesystem::remove(out);
    std::ofstream(cfg) << R"({"integration": {"dt_s": -1}})";
    const std::string cmd = std::string(HXTUBE_BINARY) + " run " + cfg.string() + " -o " + out.string() + " 2>/dev/null";
    const int rc = std::system(cmd.c_str());
    CHECK(WEXITSTATUS(rc) == 2);
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK_FALSE(std::filesystem::exists(out.string() + ".partial"));
    std::ofstream(cfg) << "{ not json";
    CHECK(WEXITSTATUS(std::system(cmd.c_str())) == 2);
}

TEST_CASE("regression, fuzzer crash b9cbc4c6: a JSON number no double can hold is a config error") {
    CHECK_THROWS_AS(parse_json_text("[\n 6569E5555555555\n]", "test"), ConfigError);
    CHECK_THROWS_AS(parse_run_config(parse_json_text(R"({"support": {"K_N_per_m": 1e999}})", "test")), ConfigError);
}

TEST_CASE("an unknown key or subcommand close to a known one is named: did you mean") {
    CHECK(nearest_spelling("duraton_s", {"dt_s", "duration_s", "scheme"}) == "duration_s");
    CHECK(nearest_spelling("clearence_m", {"clearance_m", "roughness_m"}) == "clearance_m");
    CHECK(nearest_spelling("dopri", {"dt_s", "duration_s", "scheme"}).empty());  // too far: no guess
    CHECK(nearest_spelling("ab", {"dt"}).empty());                                 // short words: exact only
    try {
        parse_run_config(nlohmann::json::parse(R"({"support": {"clearence_m": 2e-4}})"));
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK(e.path() == "/support/clearence_m");
        CHECK(std::string(e.what()).find("did you mean \"clearance_m\"") != std::string::npos);
    }
    const std::string said = test::scratch_in("hxtube_config_test", "subcommand.txt").string();
    CHECK(test::spawn({HXTUBE_BINARY, "swep"}, said).code == 2);
    std::ifstream in(said);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("did you mean \"hxtube sweep\"") != std::string::npos);
}

namespace {

// The paths of the schema's leaves (array elements '*'), as run_key_meaning() takes them; a
// sweep's base (a reference to the run config's schema) is the run config's.
void schema_leaves(const json& s, const std::string& path, std::vector<std::string>& out) {
    if (s.contains("$ref")) return;
    if (s.contains("properties") && !s["properties"].empty()) {
        for (const auto& [k, v] : s["properties"].items()) schema_leaves(v, path + "/" + k, out);
    } else if (s.contains("items") && s["items"].contains("properties") && !s["items"]["properties"].empty()) {
        for (const auto& [k, v] : s["items"]["properties"].items()) schema_leaves(v, path + "/*/" + k, out);
    } else {
        out.push_back(path);
    }
}

}  // namespace

// Every leaf has a meaning, and every meaning's pattern names a leaf.
void check_meanings(const json& schema, const std::vector<KeyMeaning>& table, std::string (*meaning)(const std::string&),
                    std::size_t at_least) {
    std::vector<std::string> leaves;
    schema_leaves(schema, "", leaves);
    REQUIRE(leaves.size() > at_least);
    for (const std::string& p : leaves) {
        INFO(p);
        CHECK_FALSE(meaning(p).empty());
    }
    for (const KeyMeaning& m : table) {
        INFO(m.pattern);
        CHECK(std::any_of(leaves.begin(), leaves.end(), [&](const std::string& p) { return key_pattern_matches(m.pattern, p); }));
    }
}

TEST_CASE("every config key the parsers declare has a meaning, and every meaning a declared key") {
    SUBCASE("run config") { check_meanings(run_config_schema(), run_key_meanings(), run_key_meaning, 150); }
    SUBCASE("sweep config") { check_meanings(sweep_config_schema(), sweep_key_meanings(), sweep_key_meaning, 50); }
    // A support of the list means what the support block's key means.
    CHECK(run_key_meaning("/supports/*/clearance_m") == run_key_meaning("/support/clearance_m"));
}
