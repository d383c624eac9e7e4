#include "config_reader.hpp"

#include "config_declarations.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>

namespace hxtube {

std::string ConfigError::prefix(const std::string& path) { return "config error at " + path + ": "; }

ConfigError ConfigError::at(const std::string& path, const std::string& detail) { return ConfigError(path, prefix(path) + detail); }

ConfigError ConfigError::under(const std::string& prefix, const std::string& context) const {
    const std::string at = ConfigError::prefix(path_);
    std::string detail = what();
    if (detail.rfind(at, 0) == 0) detail = detail.substr(at.size());
    const std::string path = path_ == "/" ? prefix : prefix + path_;
    return ConfigError::at(path, fmt::format("{}{}", context, detail));
}

std::string Range::describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi)
        return fmt::format("a number in {}{:g}, {:g}{}", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
    if (has_lo) return fmt::format("a number {} {:g}", lo_open ? ">" : ">=", lo);
    if (has_hi) return fmt::format("a number {} {:g}", hi_open ? "<" : "<=", hi);
    return "a finite number";
}

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
}

namespace {
// The declaration of `key` of `node` for the schema (config_declarations.hpp).
void declare(const ConfigNode& node, const std::string& key, const char* kind, KeyDeclaration d = {}) {
    if (!recording_declarations()) return;
    d.document = node.units().get();
    d.path = node.path_of(key);
    d.kind = kind;
    record_declaration(std::move(d));
}
}  // namespace

ConfigNode::ConfigNode(const nlohmann::json* source, nlohmann::json& resolved, std::string path,
                       std::shared_ptr<UnitMap> units)
    : source_(source), resolved_(&resolved), path_(std::move(path)),
      units_(units ? std::move(units) : std::make_shared<UnitMap>()) {
    if (source_ && !source_->is_object())
        throw ConfigError::at(path_.empty() ? "/" : path_, fmt::format("expected an object, got {}", source_->dump()));
    if (!resolved_->is_object()) *resolved_ = nlohmann::json::object();
}

void ConfigNode::fail(const std::string& key, const std::string& expected) const {
    const std::string p = path_of(key);
    std::string got = "nothing";
    if (source_ && source_->contains(key)) got = source_->at(key).dump();
    throw ConfigError::at(p, fmt::format("expected {}, got {}", expected, got));
}

const nlohmann::json* ConfigNode::lookup(const std::string& key) {
    seen_.insert(key);
    if (!source_) return nullptr;
    auto it = source_->find(key);
    return it == source_->end() || it->is_null() ? nullptr : &*it;
}

bool ConfigNode::has(const std::string& key) const {
    asked_.insert(key);
    const bool present = source_ && source_->contains(key);
    // A key asked for and absent is one the reader knows: the schema's exploration gives it.
    if (!present) declare(*this, key, "asked");
    return present;
}

const nlohmann::json* ConfigNode::raw(const std::string& key) {
    declare(*this, key, "raw");
    const nlohmann::json* v = lookup(key);
    if (v) (*resolved_)[key] = *v;  // resolved as given; the caller checks it
    return v;
}

std::vector<double> ConfigNode::numbers(const std::string& key, const char* unit, const Range& r,
                                       const std::string& expected) {
    const nlohmann::json* j = raw(key);
    if (!j || !j->is_array() || j->size() < 2) fail(key, expected);
    std::vector<double> v;
    for (const auto& x : *j) {
        if (!x.is_number() || !r.contains(x.get<double>())) fail(key, expected);
        v.push_back(x.get<double>());
    }
    declare_unit(key, unit);
    return v;
}

void ConfigNode::declare_unit(const std::string& key, const char* unit) { (*units_)[path_of(key)] = unit; }

double ConfigNode::number(const std::string& key, const char* unit, double fallback, const Range& r) {
    KeyDeclaration d;
    d.unit = unit;
    if (r.contains(fallback)) d.fallback = fallback;
    d.range = r;
    declare(*this, key, "number", std::move(d));
    declare_unit(key, unit);
    const nlohmann::json* v = lookup(key);
    double x = fallback;
    if (v) {
        if (!v->is_number()) fail(key, r.describe());
        x = v->get<double>();
    }
    if (!r.contains(x)) fail(key, r.describe());
    (*resolved_)[key] = x;
    return x;
}

double ConfigNode::required_number(const std::string& key, const char* unit, const Range& r) {
    KeyDeclaration d;  // no default (number() below declares its placeholder 0; they disagree)
    d.unit = unit;
    d.range = r;
    declare(*this, key, "number", std::move(d));
    if (!lookup(key)) fail(key, r.describe());
    return number(key, unit, 0.0, r);
}

std::int64_t ConfigNode::integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                 std::int64_t hi) {
    KeyDeclaration d;
    if (fallback >= lo && fallback <= hi) d.fallback = fallback;
    d.lo = lo;
    d.hi = hi;
    declare(*this, key, "integer", std::move(d));
    const nlohmann::json* v = lookup(key);
    std::int64_t x = fallback;
    const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
    if (v) {
        // JSON has one number type: 3.0 is the integer 3 (a whole number in range), 3.5 is not.
        if (!v->is_number()) fail(key, expected);
        const double d = v->get<double>();
        if (v->is_number_integer()) x = v->get<std::int64_t>();
        else if (d == std::floor(d) && d >= static_cast<double>(lo) && d <= static_cast<double>(hi)) x = static_cast<std::int64_t>(d);
        else fail(key, expected);
    }
    if (x < lo || x > hi) fail(key, expected);
    declare_unit(key, "1");
    (*resolved_)[key] = x;
    return x;
}

bool ConfigNode::boolean(const std::string& key, bool fallback) {
    KeyDeclaration d;
    d.fallback = fallback;
    declare(*this, key, "boolean", std::move(d));
    const nlohmann::json* v = lookup(key);
    bool x = fallback;
    if (v) {
        if (!v->is_boolean()) fail(key, "true or false");
        x = v->get<bool>();
    }
    (*resolved_)[key] = x;
    return x;
}

std::string ConfigNode::choice(const std::string& key, const std::string& fallback,
                               std::initializer_list<const char*> allowed) {
    return choice(key, fallback, std::vector<std::string>(allowed.begin(), allowed.end()));
}

std::string ConfigNode::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
    KeyDeclaration d;
    d.fallback = fallback;
    d.choices = allowed;
    declare(*this, key, "choice", std::move(d));
    const nlohmann::json* v = lookup(key);
    std::string x = fallback;
    std::string expected = "one of";
    for (const std::string& a : allowed) expected += fmt::format(" \"{}\"", a);
    if (v) {
        if (!v->is_string()) fail(key, expected);
        x = v->get<std::string>();
    }
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || x == a;
    if (!ok) fail(key, expected);
    (*resolved_)[key] = x;
    return x;
}

std::string ConfigNode::text(const std::string& key, const std::string& fallback) {
    KeyDeclaration d;
    d.fallback = fallback;
    declare(*this, key, "text", std::move(d));
    const nlohmann::json* v = lookup(key);
    std::string x = fallback;
    if (v) {
        if (!v->is_string()) fail(key, "a string");
        x = v->get<std::string>();
    }
    (*resolved_)[key] = x;
    return x;
}

ConfigNode ConfigNode::object(const std::string& key) {
    declare(*this, key, "object");
    const nlohmann::json* v = lookup(key);
    if (v && !v->is_object()) fail(key, "an object");
    return ConfigNode(v, (*resolved_)[key], path_of(key), units_);
}

std::vector<ConfigNode> ConfigNode::objects(const std::string& key) {
    declare(*this, key, "objects");
    const nlohmann::json* v = lookup(key);
    std::vector<ConfigNode> out;
    nlohmann::json& arr = (*resolved_)[key];
    arr = nlohmann::json::array();
    if (!v) return out;
    if (!v->is_array()) fail(key, "an array of objects");
    for (std::size_t i = 0; i < v->size(); ++i) arr.push_back(nlohmann::json::object());
    for (std::size_t i = 0; i < v->size(); ++i) {
        const nlohmann::json& el = (*v)[i];
        const std::string p = fmt::format("{}/{}", path_of(key), i);
        if (!el.is_object())
            throw ConfigError::at(p, fmt::format("expected an object, got {}", el.dump()));
        out.emplace_back(&el, arr[i], p, units_);
    }
    return out;
}

std::string nearest_spelling(const std::string& word, const std::vector<std::string>& candidates) {
    // Levenshtein distance, one row at a time.
    auto distance = [](const std::string& a, const std::string& b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
                diagonal = up;
            }
        }
        return row[b.size()];
    };
    std::string best;
    std::size_t best_d = std::min<std::size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates)
        if (const std::size_t d = distance(word, c); d < best_d) { best = c; best_d = d; }
    return best;
}

void ConfigNode::finish() const {
    if (!source_) return;
    for (auto it = source_->begin(); it != source_->end(); ++it) {
        if (!seen_.count(it.key())) {
            const std::string p = path_of(it.key());
            std::vector<std::string> known(seen_.begin(), seen_.end());
            known.insert(known.end(), asked_.begin(), asked_.end());
            const std::string near = nearest_spelling(it.key(), known);
            throw ConfigError::at(p, fmt::format("unknown key{}",
                                             near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
        }
    }
}

void check_writable_output(const std::string& path, const std::string& option) {
    if (path.empty()) throw ConfigError(option, fmt::format("error in {}: a file name is needed", option));
    const std::filesystem::path p(path);
    const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    if (std::filesystem::is_directory(p) || !std::filesystem::is_directory(dir) || access(dir.c_str(), W_OK) != 0)
        throw ConfigError(option, fmt::format("error in {}: cannot write {} (no such directory, or not writable)", option, path));
}

void merge_fragment(nlohmann::json& doc, const std::string& file) {
    const nlohmann::json fragment = read_json_file(file);
    if (!fragment.is_object()) throw ConfigError("/", fmt::format("config error in {}: expected an object", file));
    doc.merge_patch(fragment);
}

void apply_overrides(nlohmann::json& doc, const std::vector<std::string>& sets) {
    for (const std::string& s : sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || s.empty() || s[0] != '/')
            throw ConfigError("--set", fmt::format("error in --set \"{}\": expected /json/pointer=value", s));
        const std::string value = s.substr(eq + 1);
        nlohmann::json v = parse_json_or_discarded(value);
        if (v.is_discarded()) v = value;
        try {
            doc[nlohmann::json::json_pointer(s.substr(0, eq))] = v;
        } catch (const nlohmann::json::exception& e) {
            throw ConfigError("--set", fmt::format("error in --set \"{}\": {}", s, e.what()));
        }
    }
}

namespace {

struct TooDeep {};

nlohmann::json parse_bounded(const std::string& text) {
    return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxJsonDepth) throw TooDeep{};
        return true;
    });
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
    try {
        return parse_bounded(text);
    } catch (const TooDeep&) {
        throw ConfigError("/", fmt::format("config error in {}: JSON nested deeper than {} levels", origin,
                                           kMaxJsonDepth));
    } catch (const nlohmann::json::exception& e) {
        // parse_error, and out_of_range for a number no double can hold (found by the fuzzer).
        throw ConfigError("/", fmt::format("config error in {}: not valid JSON ({})", origin, e.what()));
    }
}

nlohmann::json parse_json_or_discarded(const std::string& text) {
    try {
        return parse_bounded(text);
    } catch (const TooDeep&) {
    } catch (const nlohmann::json::exception&) {
    }
    return nlohmann::json(nlohmann::json::value_t::discarded);
}

nlohmann::json read_json_file(const std::string& file) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (!std::filesystem::exists(status))
        throw ConfigError("/", fmt::format("config error: cannot read {}: no such file", file));
    if (ec || !std::filesystem::is_regular_file(status))
        throw ConfigError("/", fmt::format("config error: cannot read {}: not a regular file", file));
    if (std::filesystem::file_size(file, ec) > kMaxConfigBytes)
        throw ConfigError("/", fmt::format("config error: {} is over {} MiB; not a config", file,
                                           kMaxConfigBytes >> 20));
    std::ifstream in(file);
    if (!in) throw ConfigError("/", fmt::format("config error: cannot read {}", file));
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_json_text(ss.str(), file);
}

}  // namespace hxtube
