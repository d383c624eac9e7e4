// The step loop does not allocate: a counting global operator new around a whole Case 1 run.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hxtube/time/rk4.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's buffers), so that every new meets its own delete.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    ++allocations;
    return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

TEST_CASE("the RK4 step loop with the metrics observer allocates nothing") {
    using namespace hxtube;
    const RunSpec spec = test::case1(1e-6);
    const Tube2Dof sys = make_tube_2dof(spec);
    ImpactMetricsOptions o;
    o.clearance_m = spec.support.clearance_m;
    ImpactMetricsObserver metrics(o);  // reserves its impact list up front
    long during = -1;
    std::int64_t steps = 0;
    auto observe = [&](const auto& s) {
        if (s.dt > 0 && during < 0) during = allocations.load();  // first accepted step
        metrics(s);
        ++steps;
    };
    const long before = allocations.load();
    const IntegrateResult r = integrate_const(sys, Rk4<Tube2Dof>{}, spec.initial, 0.0, spec.integration.duration_s,
                                              spec.integration.dt_s, observe);
    const long after = allocations.load();
    REQUIRE(r.status == StepStatus::ok);
    CHECK(steps == 20001);
    CHECK(during >= before);
    CHECK(after - during == 0);
}
