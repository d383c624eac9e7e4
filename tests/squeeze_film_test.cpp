#include <doctest/doctest.h>
#include "hxtube/squeeze_film.hpp"
TEST_CASE("placeholder") { CHECK(hxtube::side_leakage(0.0) == 0.0); }
