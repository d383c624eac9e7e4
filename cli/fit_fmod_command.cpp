// `hxtube fit-fmod RESULTS.h5`: F_mod, eq. (24), refitted from a model_ratio sweep over L/D
// (sweeps/fmod_refit), printed as a table or one JSON object, and optionally written as a config
// fragment.
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <memory>

#include "analyses/fmod_refit.hpp"
#include "commands.hpp"
#include "hxtube/core/parameters.hpp"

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

nlohmann::json to_json(const FmodRefit& r, const std::string& column) {
    const FmodCoefficients paper;
    const QuadraticFit& fixed = r.fixed;
    nlohmann::json out{{"column", column}, {"b", fixed.b}, {"c", fixed.c}, {"se_b", fixed.se_b}, {"se_c", fixed.se_c},
                       {"r2", fixed.r2}, {"max_abs_residual", fixed.max_abs_residual}, {"n", fixed.n},
                       {"free_intercept", to_json(r.free)}, {"paper", {{"b", paper.b}, {"c", paper.c}}}};
    if (r.groups.empty()) return out;
    nlohmann::json per = nlohmann::json::array();
    for (const FmodGroupFit& g : r.groups) {
        nlohmann::json j{{"parameters", g.parameters}};
        if (g.fit) {
            j["fit"] = to_json(*g.fit);
        } else {
            j["fit"] = nullptr;
            j["why"] = g.why;
        }
        per.push_back(j);
    }
    out["groups"] = per;
    out["spread"] = {{"b_min", r.b_min}, {"b_max", r.b_max}, {"c_min", r.c_min}, {"c_max", r.c_max}};
    return out;
}

void write_config_fragment(const std::string& path, const QuadraticFit& fixed) {
    const nlohmann::json fragment{{"film", {{"model", "short_modified"}, {"fmod", {{"b", fixed.b}, {"c", fixed.c}}}}}};
    std::ofstream(path) << fragment.dump(2) << '\n';
    if (!std::ofstream(path, std::ios::app)) throw std::runtime_error("cannot write " + path);
}

void print_refit(const FmodRefit& r, const FitArgs& a) {
    const FmodCoefficients paper;
    const QuadraticFit &fixed = r.fixed, &free = r.free;
    fmt::print("F_mod = 1 / (1 + b L/D + c (L/D)^2), fitted to {} of {} ({} points)\n\n", a.column, a.file, fixed.n);
    fmt::print("                   b                     c                    R^2      max |residual|\n");
    fmt::print("hxtube (a = 1)     {:.4f} +- {:.4f}     {:.4f} +- {:.4f}     {:.6f}  {:.4f}\n", fixed.b, fixed.se_b,
               fixed.c, fixed.se_c, fixed.r2, fixed.max_abs_residual);
    fmt::print("paper              {:.4f}                {:.4f}\n", paper.b, paper.c);
    fmt::print("free intercept     a = {:.4f} +- {:.4f}, b = {:.4f} +- {:.4f}, c = {:.4f} +- {:.4f}, R^2 = {:.6f}, max |residual| {:.4f}\n",
               free.a, free.se_a, free.b, free.se_b, free.c, free.se_c, free.r2, free.max_abs_residual);
    fmt::print("ratio at L/D = 1   hxtube {:.4f}, paper fit {:.4f}\n", 1 + fixed.b + fixed.c, 1 + paper.b + paper.c);
    if (!r.groups.empty()) {
        fmt::print("\nper combination of the other swept parameters (a = 1):\n");
        for (const FmodGroupFit& g : r.groups) {
            std::string key;
            for (const auto& [name, value] : g.parameters) key += fmt::format("{}={:g} ", name, value);
            if (!g.fit) fmt::print("  {:<40} no fit: {}\n", key, g.why);
            else fmt::print("  {:<40} b = {:+.4f}  c = {:.4f}  R^2 = {:.5f}\n", key, g.fit->b, g.fit->c, g.fit->r2);
        }
        fmt::print("  spread: b in [{:.4f}, {:.4f}], c in [{:.4f}, {:.4f}]\n", r.b_min, r.b_max, r.c_min, r.c_max);
    }
    if (!a.write_config.empty()) fmt::print("\nwrote {} (use with --merge)\n", a.write_config);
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
        const FmodRefit r = refit_fmod(a->file, a->column);
        if (!a->write_config.empty()) write_config_fragment(a->write_config, r.fixed);
        if (a->json) std::cout << to_json(r, a->column).dump() << '\n';
        else print_refit(r, *a);
        return 0;
    });
}

}  // namespace hxtube
