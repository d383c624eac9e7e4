#include "run/sweep_config.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "config_reader.hpp"
#include "run/config_document.hpp"
#include "hxtube/core/invariant.hpp"
#include "run/sample_design.hpp"
#include "run_config.hpp"
#include "storage/results_layout.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

// The config as a fingerprint sees it: descriptions dropped and every number a double, so that
// a new description or 2 written as 2.0 is not another sweep.
json canonical(const json& j) {
    if (j.is_number()) return json(j.get<double>());
    if (j.is_array()) {
        json a = json::array();
        for (const json& x : j) a.push_back(canonical(x));
        return a;
    }
    if (!j.is_object()) return j;
    json o = json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "description") o[it.key()] = canonical(it.value());
    return o;
}

std::string fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
    return fmt::format("{:016x}", h);
}

struct Axis {
    ParameterColumn column;
    std::vector<double> values;
};

std::vector<double> axis_values(ConfigNode& n) {
    if (n.has("values")) {
        const json* v = n.raw("values");
        if (!v || !v->is_array() || v->empty()) n.fail("values", "a non-empty array of numbers");
        std::vector<double> out;
        for (const json& x : *v) {
            if (!x.is_number()) n.fail("values", "a non-empty array of numbers");
            out.push_back(x.get<double>());
        }
        return out;
    }
    const std::string scale = n.choice("scale", "lin", {"lin", "log"});
    const double a = n.required_number("start", "", any_number());
    const double b = n.required_number("stop", "", any_number());
    const auto num = n.integer("num", 0, 1, 1'000'000);
    if (scale == "log" && !(a > 0 && b > 0)) n.fail("start", "start and stop > 0 on a log axis");
    std::vector<double> out;
    for (std::int64_t i = 0; i < num; ++i) {
        const double w = num == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(num - 1);
        out.push_back(scale == "lin" ? a + w * (b - a) : a * std::pow(b / a, w));
    }
    return out;
}

// The parent of `ptr` must exist in `base` (so a typo in a path is an error, not a new key).
void check_path(const json& base, const std::string& ptr, ConfigNode& at, const std::string& key) {
    json::json_pointer p;
    try {
        p = json::json_pointer(ptr);
    } catch (const json::exception&) {
        at.fail(key, "a JSON pointer such as \"/support/clearance_m\"");
    }
    if (p.empty()) at.fail(key, "a JSON pointer to a parameter, not the whole config");
    const json::json_pointer parent = p.parent_pointer();
    if (!parent.empty() && !base.contains(parent))
        at.fail(key, fmt::format("a path whose parent {} exists in the base config", parent.to_string()));
    const json& container = parent.empty() ? base : base.at(parent);
    if (container.is_array()) {
        const std::string last = p.back();
        if (last.empty() || last.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(last) >= container.size())
            at.fail(key, fmt::format("an index below {} into {}", container.size(), parent.to_string()));
    }
}

}  // namespace

std::vector<std::string> SweepPlan::analysis_names() const {
    std::vector<std::string> n;
    for (const auto& a : analyses)
        for (const ColumnGroup& g : a->active_column_groups()) n.push_back(g.name);
    return n;
}

namespace {

struct Base {
    json given, resolved;
    UnitMap units;  // of every number of the run config
};

// The unit a run-config key declares; a sweep can only vary numbers.
std::string unit_of(const Base& base, const std::string& path, ConfigNode& at, const std::string& key) {
    const auto it = base.units.find(path);
    if (it == base.units.end()) at.fail(key, fmt::format("a path to a numeric parameter of the run config ({} is not one)", path));
    return it->second;
}

// The base (inline: with_inline_base has read a base_config file); as given and as resolved.
Base read_base(ConfigNode& root) {
    json base = json::object();
    if (const json* b = root.raw("base")) {
        if (!b->is_object()) root.fail("base", "a run configuration object");
        base = *b;
    }
    try {
        RunConfig rc = parse_run_config(base);
        return {base, std::move(rc.resolved), std::move(rc.units)};
    } catch (const ConfigError& e) {
        throw e.under("/base", "in the sweep's base: ");
    }
}

// A sampled axis' distribution, its bounds and location in the parameter's unit.
Distribution read_distribution(ConfigNode& a, const std::string& unit) {
    Distribution d;
    d.kind = a.choice("distribution", "uniform", {"uniform", "log_uniform", "normal", "lognormal"});
    const char* u = unit.c_str();
    const bool bounded = d.kind == "uniform" || d.kind == "log_uniform";
    const Range bound = d.kind == "log_uniform" ? positive() : d.kind == "lognormal" ? non_negative() : any_number();
    d.low = bounded || a.has("low") ? a.required_number("low", u, bound) : -INFINITY;
    d.high = bounded || a.has("high") ? a.required_number("high", u, bound) : INFINITY;
    if (!(d.high > d.low)) a.fail("high", fmt::format("a bound above low = {:g}", d.low));
    if (d.kind == "normal") {
        d.mean = a.required_number("mean", u, any_number());
        d.std = a.required_number("std", u, positive());
    } else if (d.kind == "lognormal") {
        d.median = a.required_number("median", u, positive());
        d.sigma_log = a.required_number("sigma_log", "1", positive());
    }
    return d;
}

// `sampling`: the design's method, or none for a grid or zip of listed values.
std::vector<Axis> read_axes(ConfigNode& root, const Base& base, const std::optional<SampleMethod>& sampling,
                            std::int64_t samples, std::uint64_t seed) {
    std::vector<Axis> axes;
    std::vector<Distribution> distributions;
    for (ConfigNode& a : root.objects("axes")) {
        Axis ax;
        ax.column.path = a.text("path", "");
        check_path(base.resolved, ax.column.path, a, "path");
        for (const Axis& other : axes)
            if (other.column.path == ax.column.path) a.fail("path", "a path no other axis sweeps (combine them in one axis)");
        const std::string leaf = json::json_pointer(ax.column.path).back();
        ax.column.name = a.text("name", leaf);
        ax.column.unit = unit_of(base, ax.column.path, a, "path");
        if (sampling) distributions.push_back(read_distribution(a, ax.column.unit));
        else ax.values = axis_values(a);
        a.finish();
        axes.push_back(std::move(ax));
    }
    if (sampling) {
        if (axes.empty()) root.fail("axes", "the sampled parameters (a sampling study needs at least one axis)");
        const std::vector<std::vector<double>> columns = sample_design(*sampling, samples, seed, distributions);
        for (std::size_t j = 0; j < axes.size(); ++j) axes[j].values = columns[j];
    }
    return axes;
}

// Explicit parameter sets, each run over the axes; one unnamed empty set without a list.
struct Tube {
    std::string name;
    std::vector<std::pair<std::string, json>> set;
    UnitMap units;  // of the numbers it sets
};

std::vector<Tube> read_tubes(ConfigNode& root, const Base& base) {
    std::vector<Tube> tubes;
    for (ConfigNode& t : root.objects("tubes")) {
        Tube tube;
        tube.name = t.text("name", fmt::format("tube {}", tubes.size()));
        ConfigNode set = t.object("set");
        t.finish();
        if (const json* s = t.raw("set"); s) {
            for (auto it = s->begin(); it != s->end(); ++it) {
                check_path(base.resolved, it.key(), set, it.key());
                tube.set.emplace_back(it.key(), it.value());
                if (it.value().is_number()) tube.units[it.key()] = unit_of(base, it.key(), set, it.key());
            }
        }
        tubes.push_back(std::move(tube));
    }
    if (tubes.empty()) tubes.push_back(Tube{});
    return tubes;
}

// Each analysis named under "analyses", in the registry's order.
std::vector<std::shared_ptr<const Analysis>> read_analyses(ConfigNode& root, const json& base) {
    ConfigNode an = root.object("analyses");
    std::vector<std::shared_ptr<const Analysis>> out;
    std::string names;
    for (const AnalysisInfo& info : registered_analyses()) {
        names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", info.name);
        if (!an.has(info.name)) continue;
        ConfigNode options = an.object(info.name);
        out.push_back(info.make(options, base));
        options.finish();
    }
    an.finish();
    if (out.empty()) an.fail("transient", fmt::format("at least one analysis ({})", names));
    return out;
}

// The axes, then every numeric key a tube sets (in first-seen order), with unique names.
std::vector<ParameterColumn> parameter_columns(const std::vector<Axis>& axes, const std::vector<Tube>& tubes) {
    std::vector<ParameterColumn> params;
    for (const Axis& a : axes) params.push_back(a.column);
    std::set<std::string> names;
    for (const auto& p : params)
        if (!names.insert(p.name).second)
            throw ConfigError::at("/axes", fmt::format("two axes are named \"{}\"; give one a \"name\"", p.name));
    for (const Tube& t : tubes)
        for (const auto& [path, value] : t.set) {
            if (!value.is_number()) continue;
            bool known = false;
            for (const auto& p : params) known = known || p.path == path;
            if (known) continue;
            const std::string leaf = json::json_pointer(path).back();
            std::string name = leaf;
            for (int k = 2; names.count(name); ++k) name = fmt::format("{}_{}", leaf, k);
            names.insert(name);
            params.push_back({name, path, t.units.at(path)});
        }
    return params;
}

// The number of points, checked against kMaxSweepPoints before anything is expanded (the
// product of the axes' lengths can overflow any integer type).
std::size_t count_points(const std::vector<Axis>& axes, bool zip, std::size_t tubes) {
    double n = static_cast<double>(tubes);
    if (zip && !axes.empty()) n *= static_cast<double>(axes[0].values.size());
    if (!zip)
        for (const Axis& a : axes) n *= static_cast<double>(a.values.size());
    if (n > static_cast<double>(kMaxSweepPoints))
        throw ConfigError::at("/axes", fmt::format("the sweep has {:.4g} points, more than the {} one "
                                               "sweep may have; split it into several configs", n, kMaxSweepPoints));
    return static_cast<std::size_t>(n);
}

}  // namespace

struct SweepPoints::Source {
    json base;
    std::vector<Axis> axes;
    bool zip = false;
    std::vector<Tube> tubes;
    std::vector<ParameterColumn> params;
    std::size_t combos = 0;  // points per tube

    SweepPoint point(std::size_t id) const {
        const std::size_t ti = id / combos, c = id % combos;
        json cfg = base;
        for (const auto& [path, value] : tubes[ti].set) cfg[json::json_pointer(path)] = value;
        std::string where;
        std::size_t rest = c;
        for (std::size_t ai = axes.size(); ai-- > 0;) {
            const std::size_t n = axes[ai].values.size();
            const std::size_t k = zip ? c : rest % n;
            rest = zip ? rest : rest / n;
            cfg[json::json_pointer(axes[ai].column.path)] = axes[ai].values[k];
            where = fmt::format("{}={:g} ", axes[ai].column.name, axes[ai].values[k]) + where;
        }
        SweepPoint p;
        p.id = static_cast<std::int64_t>(id);
        p.tube_index = static_cast<std::int64_t>(ti);
        try {
            const RunConfig rc = parse_run_config(cfg);
            p.spec = rc.spec;
            for (const ParameterColumn& col : params) {
                const json& v = rc.resolved.contains(json::json_pointer(col.path)) ? rc.resolved.at(json::json_pointer(col.path))
                                                                                   : cfg.at(json::json_pointer(col.path));
                p.params.push_back(v.is_number() ? v.get<double>() : NAN);
            }
        } catch (const ConfigError& e) {
            throw ConfigError(e.path(), fmt::format("in sweep point {} ({}{}): {}", p.id,
                                                    tubes[ti].name.empty() ? "" : tubes[ti].name + ", ", where, e.what()));
        }
        p.spec.keep_history = false;
        // Each point its own realisation of the random forces, from the config's seed and the
        // point's identity alone: the same whatever rank or thread runs it.
        const auto stream = static_cast<std::uint64_t>(p.id);
        for (auto& l : p.spec.loads) l = l->reseeded(stream);
        return p;
    }
};

std::size_t SweepPoints::size() const { return src_ ? src_->combos * src_->tubes.size() : 0; }

SweepPoint SweepPoints::operator[](std::size_t id) const {
    HXTUBE_INVARIANT(id < size(), "a sweep point id within the sweep");
    return src_->point(id);
}

void check_planned_steps(double steps, double cap, const std::string& path, const std::string& what) {
    if (!(steps <= cap))
        throw ConfigError::at(path, fmt::format("{} plans {:.3g} integration steps, more than the cap of "
                                            "{:.3g} (a slip in a duration, step or band?); raise the cap with --max-steps "
                                            "if this is meant", what, steps, cap));
}

namespace {

// A run config given where a sweep config is expected: say so, not "an analysis is missing".
void reject_run_config(const json& doc) {
    if (!doc.is_object() || doc.contains("analyses") || doc.contains("base") || doc.contains("base_config")) return;
    for (const char* key : {"tube", "support", "supports", "fluid", "film", "initial", "excitation", "integration"})
        if (doc.contains(key))
            throw ConfigError::at("/", fmt::format("a sweep config has a \"base\" (or \"base_config\") and \"analyses\", "
                                                   "and this has \"{}\": it looks like a run config, which `hxtube run` runs",
                                                   key));
}

}  // namespace

SweepPlan parse_sweep_config(const json& given, const std::string& base_dir, double max_planned_steps) {
    SweepPlan plan;
    json resolved_sweep;
    reject_run_config(given);
    const json doc = with_inline_base(given, base_dir);
    ConfigNode root(&doc, resolved_sweep, "");
    root.text("description", "");
    const Base base = read_base(root);
    // Sampling designs draw every axis' values at once; their points go in step, as zip's.
    const std::string combine = root.choice("combine", "grid", {"grid", "zip", "latin_hypercube", "monte_carlo"});
    std::optional<SampleMethod> sampling;
    std::int64_t samples = 0;
    std::uint64_t seed = 0;
    if (combine == "latin_hypercube" || combine == "monte_carlo") {
        sampling = combine == "monte_carlo" ? SampleMethod::monte_carlo : SampleMethod::latin_hypercube;
        samples = root.integer("samples", 0, 1, static_cast<std::int64_t>(kMaxSweepPoints));  // required
        seed = static_cast<std::uint64_t>(root.integer("seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
    }
    const std::vector<Axis> axes = read_axes(root, base, sampling, samples, seed);
    const bool zip = combine != "grid";
    if (zip)
        for (std::size_t i = 1; i < axes.size(); ++i)
            if (axes[i].values.size() != axes[0].values.size())
                throw ConfigError::at(fmt::format("/axes/{}", i), fmt::format("zipped axes need equal lengths ({} vs {})",
                                                                          axes[i].values.size(), axes[0].values.size()));
    const std::vector<Tube> tubes = read_tubes(root, base);
    for (const Tube& t : tubes) plan.tube_names.push_back(t.name);
    plan.analyses = read_analyses(root, base.given);
    root.finish();

    plan.params = parameter_columns(axes, tubes);
    check_column_names(plan);
    auto source = std::make_shared<SweepPoints::Source>();
    source->combos = count_points(axes, zip, tubes.size()) / tubes.size();
    source->base = base.given;
    source->axes = axes;
    source->zip = zip;
    source->tubes = tubes;
    source->params = plan.params;
    plan.points = SweepPoints(source);
    // Every point built once: validated, its work counted, the first of each tube kept.
    for (const SweepPoint& p : plan.points) {
        for (const auto& a : plan.analyses) {
            a->validate(p);
            plan.planned_steps += a->planned_steps(p);
        }
        if (static_cast<std::size_t>(p.id) % source->combos == 0) plan.tube_heads.push_back(p);
    }
    check_planned_steps(plan.planned_steps, max_planned_steps, "/", "the sweep");

    // As resolved (every analysis' options with their defaults), the base inline: it runs again
    // as is.
    plan.config = resolved_sweep;
    plan.config["base"] = base.resolved;
    plan.config_hash = fnv1a(canonical(plan.config).dump() + fmt::format(" schema {}", kResultsSchemaVersion));
    return plan;
}

}  // namespace hxtube
