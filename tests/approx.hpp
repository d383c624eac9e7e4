// A relative comparison for the tests. doctest::Approx adds a scale of 1 to the magnitudes it
// compares, so on quantities far below 1 (metres, seconds, damping ratios) its epsilon acts as
// an absolute tolerance: Approx(1.3e-4).epsilon(1e-6) accepts 1.3e-4 +- 1e-6, a 0.8 % band.
// Here epsilon is relative to the larger magnitude; a value compared with zero needs an
// absolute bound, written as such.
#pragma once

#include <doctest/doctest.h>

namespace hxtube::test {

inline doctest::Approx approx(double value) { return doctest::Approx(value).scale(0.0); }

}  // namespace hxtube::test
