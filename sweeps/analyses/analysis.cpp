#include "analyses/analysis.hpp"

#include <fmt/format.h>

#include "registry.hpp"

namespace hxtube {

void require(const SweepPoint& p, const std::string& path, const Requirements& r) {
    if (const std::string why = unmet(p.spec, r); !why.empty())
        throw ConfigError::at(path, fmt::format("point {} has {}", p.id, why));
}

std::vector<AnalysisInfo> registered_analyses() { return Registry<AnalysisInfo>::instance().entries(); }

std::vector<std::unique_ptr<Analysis>> default_analyses() {
    std::vector<std::unique_ptr<Analysis>> out;
    for (const AnalysisInfo& a : Registry<AnalysisInfo>::instance().entries()) {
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
