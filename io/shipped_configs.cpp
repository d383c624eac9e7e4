#include "shipped_configs.hpp"

#include <stdexcept>

#include "embedded.hpp"

namespace hxtube {

nlohmann::json shipped_config(const std::string& name) {
    const char* text = embedded::config(name);
    if (!text) throw std::logic_error("no shipped config configs/" + name);
    return parse_json_text(text, "configs/" + name);
}

std::vector<std::string> shipped_config_names() {
    std::vector<std::string> names;
    for (const embedded::Config& c : embedded::configs) names.emplace_back(c.name);
    return names;
}

RunSpec shipped_run(const std::string& name) {
    const nlohmann::json doc = shipped_config(name);
    return parse_run_config(doc.contains("base") ? doc["base"] : doc).spec;
}

}  // namespace hxtube
