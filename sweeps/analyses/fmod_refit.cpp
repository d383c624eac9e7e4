#include "analyses/fmod_refit.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>
#include <utility>

#include "config_reader.hpp"
#include "storage/results_file.hpp"

namespace hxtube {

namespace {

const std::string kLd = "length_over_diameter";

// The /points columns of every swept parameter other than L/D, from the file's /parameter_columns.
std::vector<int> other_parameter_columns(const std::string& file, const Table& t) {
    const nlohmann::json params = parse_json_text(read_root_attribute(file, "parameter_columns"), file + " /parameter_columns");
    std::vector<int> others;
    for (const auto& p : params) {
        const int c = p.is_object() && p.contains("column") && p["column"].is_string() ? t.index(p["column"].get<std::string>()) : -1;
        if (c < 0)
            throw ConfigError("/parameter_columns",
                              fmt::format("error: {}: /parameter_columns names no column of /points: {}", file, p.dump()));
        if (p["column"] != kLd) others.push_back(c);
    }
    return others;
}

FmodGroupFit fit_group(const Table& t, const std::vector<int>& others, const std::vector<double>& key,
                       const std::vector<double>& x, const std::vector<double>& y) {
    FmodGroupFit g;
    for (std::size_t i = 0; i < others.size(); ++i) g.parameters[t.columns[others[i]].name] = key[i];
    try {
        g.fit = fit_quadratic(x, y, true);
    } catch (const std::invalid_argument& e) {
        g.why = e.what();
    }
    return g;
}

}  // namespace

FmodRefit refit_fmod(const std::string& file, const std::string& column) {
    const Table t = read_table(file, "points");
    for (const std::string& need : {kLd, column, std::string("status")})
        if (t.index(need) < 0)
            throw ConfigError("/points/" + need, fmt::format("error: {} has no column \"{}\": fit-fmod needs a sweep with the "
                                                             "model_ratio analysis and an axis on /support/length_over_diameter",
                                                             file, need));
    const std::vector<int> others = other_parameter_columns(file, t);
    const int cx = t.index(kLd), cy = t.index(column), cs = t.index("status");
    std::map<std::vector<double>, std::pair<std::vector<double>, std::vector<double>>> groups;
    std::vector<double> X, Y;
    for (std::size_t r = 0; r < t.rows; ++r) {
        if (t.strings[cs][r] != "ok" || !std::isfinite(t.numbers[cy][r])) continue;
        std::vector<double> key;
        for (int c : others) key.push_back(t.numbers[c][r]);
        groups[key].first.push_back(t.numbers[cx][r]);
        groups[key].second.push_back(t.numbers[cy][r]);
        X.push_back(t.numbers[cx][r]);
        Y.push_back(t.numbers[cy][r]);
    }
    FmodRefit out;
    try {
        out.fixed = fit_quadratic(X, Y, true);
        out.free = fit_quadratic(X, Y, false);
    } catch (const std::invalid_argument& e) {
        throw ConfigError("/points/" + kLd, fmt::format("error: {}: {} (L/D must be swept)", file, e.what()));
    }
    if (groups.size() < 2) return out;
    for (const auto& [key, xy] : groups) {
        out.groups.push_back(fit_group(t, others, key, xy.first, xy.second));
        if (const auto& f = out.groups.back().fit) {
            out.b_min = std::min(out.b_min, f->b);
            out.b_max = std::max(out.b_max, f->b);
            out.c_min = std::min(out.c_min, f->c);
            out.c_max = std::max(out.c_max, f->c);
        }
    }
    return out;
}

}  // namespace hxtube
