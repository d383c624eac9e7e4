#include "analysis.hpp"

#include <algorithm>
#include <stdexcept>

namespace hxtube {

namespace {
// Function-local, so that registrations from any translation unit's static initialisation find
// it constructed.
std::vector<AnalysisInfo>& registry() {
    static std::vector<AnalysisInfo> r;
    return r;
}
}  // namespace

bool register_analysis(const std::string& name, int order, AnalysisFactory make) {
    auto& r = registry();
    if (std::any_of(r.begin(), r.end(), [&](const AnalysisInfo& a) { return a.name == name; }))
        throw std::logic_error("analysis \"" + name + "\" registered twice");
    // In order, after any of the same order (insertion, not a sort: no temporary buffers during
    // static initialisation).
    const auto at = std::find_if(r.begin(), r.end(), [&](const AnalysisInfo& a) { return a.order > order; });
    r.insert(at, {name, std::move(make), order});
    return true;
}

std::vector<AnalysisInfo> registered_analyses() { return registry(); }

std::vector<std::unique_ptr<Analysis>> default_analyses() {
    std::vector<std::unique_ptr<Analysis>> out;
    for (const AnalysisInfo& a : registry()) {
        const nlohmann::json empty = nlohmann::json::object();
        nlohmann::json resolved;
        ConfigNode n(&empty, resolved, "/analyses/" + a.name);
        // Defaults must not depend on the base (a base with one harmonic stands in for any).
        const nlohmann::json base = {{"excitation", nlohmann::json::array({nlohmann::json::object()})}};
        out.push_back(a.make(n, base));
    }
    return out;
}

}  // namespace hxtube
