// Internal invariants, as distinct from user errors (ConfigError, exit 2) and numerical
// failures (StepStatus, recorded per point): a broken invariant is a programming error, thrown
// as std::logic_error with where it broke, in every build type.
#pragma once

#include <stdexcept>
#include <string>

#define HXTUBE_INVARIANT(condition, what)                                                               \
    do {                                                                                                \
        if (!(condition))                                                                               \
            throw std::logic_error(std::string("internal invariant broken at ") + __FILE__ + ":" +     \
                                   std::to_string(__LINE__) + ": " + (what));                           \
    } while (false)
