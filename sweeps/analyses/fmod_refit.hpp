// F_mod, eq. (24), refitted from a results file of a model_ratio sweep over L/D (`hxtube
// fit-fmod`): over every point, and per combination of the other swept parameters, to show how
// far the coefficients move with them.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hxtube/analyses/fmod_fit.hpp"

namespace hxtube {

struct FmodGroupFit {
    std::map<std::string, double> parameters;  // the other swept parameters' values, by column name
    std::optional<QuadraticFit> fit;           // intercept 1; none when the group's points cannot be fitted,
    std::string why;                           // and then why
};

struct FmodRefit {
    QuadraticFit fixed, free;  // intercept 1 (the paper's form) and free, over every ok point
    // One per combination of the other swept parameters, when there are several, and the range of
    // their coefficients.
    std::vector<FmodGroupFit> groups;
    double b_min = INFINITY, b_max = -INFINITY, c_min = INFINITY, c_max = -INFINITY;
};

// The ratio `column` of /points against its length_over_diameter column, over the points whose
// status is ok and whose ratio is finite. Throws ConfigError when a column is missing or L/D is
// not swept.
FmodRefit refit_fmod(const std::string& file, const std::string& column);

}  // namespace hxtube
