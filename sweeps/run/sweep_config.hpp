// The sweep configuration (docs/SWEEPS.md): a base run config plus axes and/or a list of tubes,
// whose points are validated before any work starts and built lazily, and the analyses to run
// on each.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyses/analysis.hpp"

namespace hxtube {

// The most points one sweep may have: each is validated before any work starts, and its
// results row is held in memory until the sweep ends (docs/SWEEPS.md).
inline constexpr std::size_t kMaxSweepPoints = 10'000'000;

// The most integration steps a run or sweep may plan (planned_steps) unless raised with
// --max-steps: about ten core-days at a microsecond a step, so that a slip in a duration, a
// step or a band is an error at once rather than a job that never ends (docs/SWEEPS.md).
inline constexpr double kDefaultMaxPlannedSteps = 1e12;

struct ParameterColumn {
    std::string name;  // column in the results table
    std::string path;  // JSON pointer into the run config
    std::string unit;
};

// The points, built one at a time from the axes and tubes when asked for (a grid of millions
// is never held in memory): tubes outermost, then the axes (grid: first axis slowest; zip: in
// step). Point `id` is parsed as a run config each time it is built.
class SweepPoints {
public:
    struct Source;
    SweepPoints() = default;
    explicit SweepPoints(std::shared_ptr<const Source> s) : src_(std::move(s)) {}

    std::size_t size() const;
    // Throws ConfigError naming the point and its parameters if its run config is invalid.
    SweepPoint operator[](std::size_t id) const;

    class iterator {
    public:
        iterator(const SweepPoints* p, std::size_t i) : p_(p), i_(i) {}
        SweepPoint operator*() const { return (*p_)[i_]; }
        iterator& operator++() { ++i_; return *this; }
        bool operator!=(const iterator& o) const { return i_ != o.i_; }

    private:
        const SweepPoints* p_;
        std::size_t i_;
    };
    iterator begin() const { return {this, 0}; }
    iterator end() const { return {this, size()}; }

private:
    std::shared_ptr<const Source> src_;
};

struct SweepPlan {
    nlohmann::json config;  // as resolved (defaults filled in), with the base inline
    std::vector<ParameterColumn> params;
    std::vector<std::string> tube_names;
    SweepPoints points;
    // The first point of each tube. Axes vary numbers only, so a point's structure (tube
    // model, supports) is its tube's: analyses decide their tables from these.
    std::vector<SweepPoint> tube_heads;
    // In run order (the registry's); each point runs all of them.
    std::vector<std::shared_ptr<const Analysis>> analyses;
    // Integration steps the settings imply over all points and analyses (Analysis::planned_steps).
    double planned_steps = 0;
    // The sweep's fingerprint: its canonical resolved config and the results layout's version
    // (results files and journals carry it; guards --resume and writing onto another's file).
    std::string config_hash;
    // The names of the active column groups (the file's `analyses` attribute).
    std::vector<std::string> analysis_names() const;
};

// `base_dir` resolves a "base_config" file name. Every point is built and validated once;
// throws ConfigError naming the sweep key, and if the planned steps exceed `max_planned_steps`.
SweepPlan parse_sweep_config(const nlohmann::json& doc, const std::string& base_dir,
                             double max_planned_steps = kDefaultMaxPlannedSteps);

// Throws ConfigError at `path` if `steps` (planned_steps) exceed `cap`; names --max-steps.
void check_planned_steps(double steps, double cap, const std::string& path, const std::string& what);

}  // namespace hxtube
