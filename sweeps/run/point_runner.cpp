#include "run/point_runner.hpp"

#include <chrono>
#include <exception>

#include "hxtube/core/stop_request.hpp"

namespace hxtube {

PointResult run_point(const SweepPlan& plan, const SweepPoint& p) {
    const auto start = std::chrono::steady_clock::now();
    PointResult r;
    r.id = p.id;
    PointOutput& out = r.out;
    out.row["point_id"] = p.id;
    out.row["tube_index"] = p.tube_index;
    for (std::size_t i = 0; i < plan.params.size(); ++i) out.row[plan.params[i].name] = cell(p.params[i]);
    for (const auto& a : plan.analyses) {
        // After a failure the remaining analyses do not run: their columns stay undefined.
        if (out.failure.empty()) {
            try {
                a->run(p, out);
            } catch (const std::exception& e) {
                out.failure = a->name() + ": exception: " + e.what();
            }
        }
        if (!out.failure.empty())
            for (const ColumnGroup& g : a->active_column_groups())
                for (const Column& c : g.columns)
                    out.row[c.name] = nullptr;
    }
    out.row["status"] = out.failure.empty() ? "ok" : "failed";
    out.row["failure"] = out.failure;
    out.row["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.interrupted = stop_requested();
    return r;
}

nlohmann::json to_json(const PointResult& r) {
    return {{"id", r.id}, {"row", r.out.row}, {"tables", r.out.tables}, {"failure", r.out.failure}};
}

PointResult point_result_from_json(const nlohmann::json& j) {
    PointResult r;
    r.id = j.at("id").get<std::int64_t>();
    r.out.row = j.at("row");
    r.out.tables = j.at("tables").get<std::map<std::string, std::vector<nlohmann::json>>>();
    r.out.failure = j.at("failure").get<std::string>();
    return r;
}

}  // namespace hxtube
