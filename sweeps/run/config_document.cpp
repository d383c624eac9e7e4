#include "run/config_document.hpp"

#include <filesystem>

#include "config_reader.hpp"
#include "run_config.hpp"

namespace hxtube {

bool is_sweep_config(const nlohmann::json& doc) {
    if (!doc.is_object()) return false;
    for (const char* key : kSweepConfigKeys)
        if (doc.contains(key)) return true;
    return false;
}

nlohmann::json with_inline_base(nlohmann::json doc, const std::string& base_dir) {
    if (!doc.is_object() || !doc.contains("base_config")) return doc;
    if (doc.contains("base"))
        throw ConfigError::at("/base_config", "expected either \"base\" or \"base_config\", not both");
    const nlohmann::json& name = doc["base_config"];
    if (!name.is_string()) throw ConfigError::at("/base_config", "expected a file name (a string)");
    try {
        doc["base"] = read_json_file((std::filesystem::path(base_dir) / name.get<std::string>()).string());
    } catch (const ConfigError& e) {
        const std::string what = e.what(), plain = "config error: ";
        throw ConfigError::at("/base_config", what.rfind(plain, 0) == 0 ? what.substr(plain.size()) : what);
    }
    doc.erase("base_config");
    return doc;
}

nlohmann::json prepared_config(nlohmann::json doc, const std::string& base_dir, const std::vector<std::string>& merges,
                               const std::vector<std::string>& sets) {
    if (is_sweep_config(doc)) {
        doc = with_inline_base(std::move(doc), base_dir);
        if (!merges.empty() && !doc.contains("base")) doc["base"] = nlohmann::json::object();
        for (const std::string& m : merges) merge_fragment(doc["base"], m);
    } else {
        for (const std::string& m : merges) merge_fragment(doc, m);
    }
    apply_overrides(doc, sets);
    return doc;
}

std::string config_dir(const std::string& file) {
    const std::string dir = std::filesystem::path(file).parent_path().string();
    return dir.empty() ? "." : dir;
}

nlohmann::json run_config_of(const nlohmann::json& doc, const std::string& base_dir) {
    if (!is_sweep_config(doc)) return doc;
    const nlohmann::json sweep = with_inline_base(doc, base_dir);
    return sweep.contains("base") ? sweep["base"] : nlohmann::json::object();
}

}  // namespace hxtube
