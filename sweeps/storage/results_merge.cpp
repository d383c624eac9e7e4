#include "storage/results_merge.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

#include "config_reader.hpp"
#include "run/point_runner.hpp"
#include "storage/results_file.hpp"
#include "storage/results_layout.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

std::int64_t integer_attribute(const std::string& file, const std::string& name) {
    try {
        return std::stoll(read_root_attribute(file, name));
    } catch (const std::exception&) {
        throw ConfigError(file, fmt::format("error: {} is not a slice of a sweep (no {} attribute)", file, name));
    }
}

// The cell of row r as the writer takes it.
json table_cell(const Table& t, std::size_t c, std::size_t r) {
    return t.is_string(c) ? json(t.strings[c][r]) : json(t.numbers[c][r]);
}

// The table must have the columns the plan declares, in order: a part from another hxtube
// version would otherwise be written under the wrong names.
void check_columns(const Table& t, const std::vector<Column>& cols, const std::string& part, const std::string& name) {
    bool same = t.columns.size() == cols.size();
    for (std::size_t i = 0; same && i < cols.size(); ++i) same = t.columns[i].name == cols[i].name;
    if (!same)
        throw ConfigError(part, fmt::format("error: /{} of {} does not have the columns this hxtube writes for the sweep "
                                            "(written by another version?)", name, part));
}

// The slices by index, each checked to be a complete slice of the same sweep as the first, with
// the run facts they add up to.
std::map<std::int64_t, std::string> check_slices(const std::vector<std::string>& parts, const std::string& fingerprint,
                                                 std::int64_t count, SnapshotInfo& info) {
    const std::string& first = parts.front();
    std::map<std::int64_t, std::string> slices;
    info.ranks = 0;
    for (const std::string& part : parts) {
        if (read_root_attribute(part, "fingerprint") != fingerprint || integer_attribute(part, "slice_count") != count)
            throw ConfigError(part, fmt::format("error: {} is not a slice of the same sweep as {}", part, first));
        const std::int64_t k = integer_attribute(part, "slice_index");
        if (!slices.emplace(k, part).second)
            throw ConfigError(part, fmt::format("error: {} and {} are both slice {}/{}", slices[k], part, k, count));
        if (read_root_attribute(part, "complete") != "1")
            throw ConfigError(part, fmt::format("error: {} (slice {}/{}) is not complete; finish it with sweep --resume", part,
                                                k, count));
        info.ranks += static_cast<int>(integer_attribute(part, "ranks"));
        info.threads_per_rank = static_cast<int>(integer_attribute(part, "threads_per_rank"));
        info.wall_time_s = std::max(info.wall_time_s, std::stod(read_root_attribute(part, "wall_time_s")));
    }
    std::string missing;
    for (std::int64_t k = 0; k < count; ++k)
        if (!slices.count(k)) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", k);
    if (!missing.empty())
        throw ConfigError("parts", fmt::format("error: slices {} of {} are missing", missing, count));
    return slices;
}

// Slice k's points and their tables' rows into `done`.
void read_slice(const SweepPlan& plan, std::int64_t k, std::int64_t count, const std::string& part,
                std::map<std::int64_t, PointResult>& done) {
    const std::vector<Column> point_cols = point_columns(plan);
    const Table points = read_table(part, "points");
    check_columns(points, point_cols, part, "points");
    for (std::size_t r = 0; r < points.rows; ++r) {
        PointResult p;
        for (std::size_t c = 0; c < point_cols.size(); ++c) p.out.row[point_cols[c].name] = table_cell(points, c, r);
        p.id = p.out.row["point_id"].get<std::int64_t>();
        p.out.failure = p.out.row["failure"].get<std::string>();
        if (p.id < 0 || p.id >= static_cast<std::int64_t>(plan.points.size()) || p.id % count != k)
            throw ConfigError(part, fmt::format("error: {} holds point {}, which is not in slice {}/{}", part, p.id, k, count));
        done[p.id] = std::move(p);
    }
    for (const TableSpec& spec : plan_tables(plan)) {
        const Table t = read_table(part, spec.name);
        check_columns(t, spec.columns, part, spec.name);
        for (std::size_t r = 0; r < t.rows; ++r) {
            json row = json::array();
            for (std::size_t c = 0; c < t.columns.size(); ++c) row.push_back(table_cell(t, c, r));
            const auto it = done.find(row[0].get<std::int64_t>());
            if (it == done.end())
                throw ConfigError(part, fmt::format("error: /{} of {} has a row of a point not in it", spec.name, part));
            it->second.out.tables[spec.name].push_back(std::move(row));
        }
    }
}

}  // namespace

MergeSummary merge_results(const std::string& out, const std::vector<std::string>& parts) {
    if (parts.empty()) throw ConfigError("parts", "error: merge needs the slices' files");
    const std::string first = parts.front();
    const std::string fingerprint = read_root_attribute(first, "fingerprint");
    const std::int64_t count = integer_attribute(first, "slice_count");
    const json config = parse_json_or_discarded(read_root_attribute(first, "config_json"));
    if (!config.is_object()) throw ConfigError(first, fmt::format("error: {} holds no readable sweep config", first));
    const SweepPlan plan = parse_sweep_config(config, ".");
    if (plan.config_hash != fingerprint)
        throw ConfigError(first, fmt::format("error: {} was written by another hxtube (its fingerprint is not its "
                                             "config's here)", first));
    SnapshotInfo info;
    std::map<std::int64_t, PointResult> done;
    for (const auto& [k, part] : check_slices(parts, fingerprint, count, info)) read_slice(plan, k, count, part, done);
    info.complete = done.size() == plan.points.size();
    write_results_snapshot(out, plan, done, info);
    MergeSummary s;
    s.points = static_cast<std::int64_t>(done.size());
    for (const auto& [id, r] : done) s.failed += !r.out.failure.empty();
    return s;
}

}  // namespace hxtube
