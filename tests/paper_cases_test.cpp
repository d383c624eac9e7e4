// The paper's published numbers for Case 1 and Case 2, and step convergence.
#include <doctest/doctest.h>

#include "approx.hpp"

#include <cmath>

#include "run_config.hpp"
#include "test_support.hpp"

using namespace hxtube;

TEST_CASE("Case 1: peak forces, roughness-entry force and contacts against the paper") {
    const RunResult r = run_single(test::case1(1e-6));
    REQUIRE(r.ok());
    const ImpactMetrics& m = r.metrics;
    // Paper: about 280 N normal, 160 N tangential, 65 N entering the roughness zone, two contacts.
    CHECK(m.max_normal_force_N == test::approx(280).epsilon(0.05));
    CHECK(m.normal_force_at_roughness_entry_N == test::approx(65).epsilon(0.12));
    CHECK(m.contact_count == 2);
    // Ours is lower (129 N) with the continuous tangential film; the paper's frozen film of
    // eq. (13) gives its 160 N (docs/RESULTS.md).
    CHECK(m.max_tangential_force_N == test::approx(160).epsilon(0.25));
    RunSpec frozen = test::case1(1e-6);
    frozen.support.contact_tangential_film = ContactTangentialFilm::paper_frozen;
    CHECK(run_single(frozen).metrics.max_tangential_force_N == test::approx(160).epsilon(0.05));
}

TEST_CASE("Case 1: halving dt changes the peaks by under 0.5 %") {
    for (Scheme scheme : {Scheme::rk4_added_mass, Scheme::rk4_lagged}) {
        const RunResult a = run_single(test::case1(1e-6, scheme)), b = run_single(test::case1(5e-7, scheme));
        CHECK(a.metrics.max_normal_force_N == test::approx(b.metrics.max_normal_force_N).epsilon(0.005));
        CHECK(a.metrics.max_tangential_force_N == test::approx(b.metrics.max_tangential_force_N).epsilon(0.005));
        CHECK(a.metrics.wear_work_rate_W == test::approx(b.metrics.wear_work_rate_W).epsilon(0.005));
    }
}

TEST_CASE("Case 2 (configs/case2.json): sliding reversals and two significant contacts") {
    const RunConfig c = parse_run_config(read_json_file(test::source_path("configs/case2.json")));
    RunSpec s = c.spec;
    s.keep_history = false;
    const RunResult r = run_single(s);
    REQUIRE(r.ok());
    int significant = 0;
    for (const ImpactRecord& im : r.metrics.impacts) significant += im.peak_force_N > 50.0;
    CHECK(significant == 2);
    // Paper: three reversals; ours: four in this window (docs/RESULTS.md).
    CHECK(r.metrics.sliding_reversal_count >= 3);
    CHECK(r.metrics.sliding_reversal_count <= 4);
}
