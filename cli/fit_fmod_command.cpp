// `hxtube fit-fmod RESULTS.h5`: refit F_mod, eq. (24), from a sweep with the model_ratio
// analysis over L/D; with other swept parameters, fit each combination too and report how far
// the coefficients move.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "config_reader.hpp"
#include "hxtube/fmod_fit.hpp"
#include "hxtube/parameters.hpp"
#include "results_file.hpp"

namespace hxtube {

namespace {

struct FitArgs {
    std::string file, column = "model_ratio_mean", write_config;
    bool json = false;
};

nlohmann::json to_json(const QuadraticFit& f) {
    nlohmann::json j{{"b", f.b}, {"c", f.c}, {"se_b", f.se_b}, {"se_c", f.se_c}, {"r2", f.r2},
                     {"max_abs_residual", f.max_abs_residual}, {"n", f.n}};
    if (!f.fixed_intercept) { j["a"] = f.a; j["se_a"] = f.se_a; }
    return j;
}

}  // namespace

void register_fit_fmod(CLI::App& app) {
    auto a = std::make_shared<FitArgs>();
    CLI::App* sub = app.add_subcommand("fit-fmod", "Refit the F_mod coefficients of eq. (24) from a model_ratio sweep");
    sub->add_option("results", a->file, "results file of a sweep over /support/length_over_diameter")
        ->required()->check(CLI::ExistingFile);
    sub->add_option("--column", a->column, "ratio column to fit (model_ratio_mean or model_ratio_force_weighted)");
    sub->add_flag("--json", a->json, "print the fit as one JSON object");
    sub->add_option("--write-config", a->write_config, "write the fitted coefficients as a config fragment (for --merge)");
    add_command(sub, [a] {
        const Table t = read_table(a->file, "points");
        const std::string ld = "length_over_diameter";
        for (const std::string& need : {ld, a->column, std::string("status")})
            if (t.index(need) < 0)
                throw ConfigError("/points/" + need,
                                  fmt::format("error: {} has no column \"{}\": fit-fmod needs a sweep with the model_ratio "
                                              "analysis and an axis on /support/length_over_diameter", a->file, need));
        // Group by every other swept parameter.
        const nlohmann::json params =
            parse_json_text(read_root_attribute(a->file, "parameter_columns"), a->file + " /parameter_columns");
        std::vector<int> others;
        for (const auto& p : params) {
            const int c = p.is_object() && p.contains("column") && p["column"].is_string()
                              ? t.index(p["column"].get<std::string>()) : -1;
            if (c < 0)
                throw ConfigError("/parameter_columns", fmt::format("error: {}: /parameter_columns names no column "
                                                                    "of /points: {}", a->file, p.dump()));
            if (p["column"] != ld) others.push_back(c);
        }
        const int cx = t.index(ld), cy = t.index(a->column), cs = t.index("status");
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
        QuadraticFit fixed, free;
        try {
            fixed = fit_quadratic(X, Y, true);
            free = fit_quadratic(X, Y, false);
        } catch (const std::invalid_argument& e) {
            throw ConfigError("/points/" + ld, fmt::format("error: {}: {} (L/D must be swept)", a->file, e.what()));
        }
        const FmodCoefficients paper;
        nlohmann::json out{{"column", a->column}, {"b", fixed.b}, {"c", fixed.c}, {"se_b", fixed.se_b}, {"se_c", fixed.se_c},
                           {"r2", fixed.r2}, {"max_abs_residual", fixed.max_abs_residual}, {"n", fixed.n},
                           {"free_intercept", to_json(free)}, {"paper", {{"b", paper.b}, {"c", paper.c}}}};
        nlohmann::json per = nlohmann::json::array();
        double bmin = INFINITY, bmax = -INFINITY, cmin = INFINITY, cmax = -INFINITY;
        if (groups.size() > 1) {
            for (const auto& [key, xy] : groups) {
                nlohmann::json g;
                for (std::size_t i = 0; i < others.size(); ++i) g["parameters"][t.columns[others[i]].name] = key[i];
                try {
                    const QuadraticFit f = fit_quadratic(xy.first, xy.second, true);
                    g["fit"] = to_json(f);
                    bmin = std::min(bmin, f.b); bmax = std::max(bmax, f.b);
                    cmin = std::min(cmin, f.c); cmax = std::max(cmax, f.c);
                } catch (const std::invalid_argument& e) {
                    g["fit"] = nullptr;
                    g["why"] = e.what();
                }
                per.push_back(g);
            }
            out["groups"] = per;
            out["spread"] = {{"b_min", bmin}, {"b_max", bmax}, {"c_min", cmin}, {"c_max", cmax}};
        }
        if (!a->write_config.empty()) {
            const nlohmann::json fragment{{"film", {{"model", "short_modified"}, {"fmod", {{"b", fixed.b}, {"c", fixed.c}}}}}};
            std::ofstream(a->write_config) << fragment.dump(2) << '\n';
            if (!std::ofstream(a->write_config, std::ios::app)) throw std::runtime_error("cannot write " + a->write_config);
        }
        if (a->json) {
            std::cout << out.dump() << '\n';
            return 0;
        }
        fmt::print("F_mod = 1 / (1 + b L/D + c (L/D)^2), fitted to {} of {} ({} points)\n\n", a->column, a->file, fixed.n);
        fmt::print("                   b                     c                    R^2      max |residual|\n");
        fmt::print("hxtube (a = 1)     {:.4f} +- {:.4f}     {:.4f} +- {:.4f}     {:.6f}  {:.4f}\n", fixed.b, fixed.se_b,
                   fixed.c, fixed.se_c, fixed.r2, fixed.max_abs_residual);
        fmt::print("paper              {:.4f}                {:.4f}\n", paper.b, paper.c);
        fmt::print("free intercept     a = {:.4f} +- {:.4f}, b = {:.4f} +- {:.4f}, c = {:.4f} +- {:.4f}, R^2 = {:.6f}, max |residual| {:.4f}\n",
                   free.a, free.se_a, free.b, free.se_b, free.c, free.se_c, free.r2, free.max_abs_residual);
        fmt::print("ratio at L/D = 1   hxtube {:.4f}, paper fit {:.4f}\n", 1 + fixed.b + fixed.c, 1 + paper.b + paper.c);
        if (groups.size() > 1) {
            fmt::print("\nper combination of the other swept parameters (a = 1):\n");
            for (const auto& g : per) {
                std::string key;
                for (auto it = g["parameters"].begin(); it != g["parameters"].end(); ++it)
                    key += fmt::format("{}={:g} ", it.key(), it.value().get<double>());
                if (g["fit"].is_null()) fmt::print("  {:<40} no fit: {}\n", key, g["why"].get<std::string>());
                else fmt::print("  {:<40} b = {:+.4f}  c = {:.4f}  R^2 = {:.5f}\n", key, g["fit"]["b"].get<double>(),
                                g["fit"]["c"].get<double>(), g["fit"]["r2"].get<double>());
            }
            fmt::print("  spread: b in [{:.4f}, {:.4f}], c in [{:.4f}, {:.4f}]\n", bmin, bmax, cmin, cmax);
        }
        if (!a->write_config.empty()) fmt::print("\nwrote {} (use with --merge)\n", a->write_config);
        return 0;
    });
}

}  // namespace hxtube
