#include "run/config_schema.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "config_declarations.hpp"
#include "run/config_descriptions.hpp"
#include "run/config_document.hpp"
#include "run/sweep_config.hpp"
#include "shipped_configs.hpp"

namespace hxtube {

namespace {

using nlohmann::json;

// The declared keys of one kind of document as a tree: objects hold their keys, arrays of
// objects their element, leaves their declaration.
struct Key {
    std::string kind;  // as KeyDeclaration, "" while only a parent of others
    KeyDeclaration decl;
    bool fallback_agrees = true;
    bool lo_agrees = true, hi_agrees = true;
    bool open = false;  // an object the parser also takes raw: any keys
    bool unit_agrees = true;
    std::map<std::string, Key> keys;
    std::unique_ptr<Key> element;
};

// The keys of a JSON pointer, unescaped (RFC 6901: ~1 is '/', ~0 is '~').
std::vector<std::string> segments(const std::string& pointer) {
    std::vector<std::string> out;
    for (std::size_t at = 1; at <= pointer.size();) {
        const std::size_t next = std::min(pointer.find('/', at), pointer.size());
        std::string key;
        for (std::size_t i = at; i < next; ++i)
            if (pointer[i] == '~' && i + 1 < next) key += pointer[++i] == '1' ? '/' : '~';
            else key += pointer[i];
        out.push_back(std::move(key));
        at = next + 1;
    }
    return out;
}

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

bool structured(const std::string& kind) { return kind == "object" || kind == "objects"; }

// One key declared again (another document, another branch): what all declarations agree on.
void merge(Key& k, const KeyDeclaration& d) {
    if (k.kind.empty()) {
        k.kind = d.kind;
        k.decl = d;
        return;
    }
    if ((k.kind == "raw" && structured(d.kind)) || (d.kind == "raw" && structured(k.kind))) {
        if (k.kind == "raw") k.kind = d.kind;
        k.open = true;
        return;
    }
    if (k.kind != d.kind) {
        k.kind = "raw";  // read as different things on different paths: any JSON
        return;
    }
    if (k.decl.fallback != d.fallback) k.fallback_agrees = false;
    if (k.decl.unit != d.unit) k.unit_agrees = false;  // a sweep axis' bounds: the swept key's unit
    // A bound that differs between documents depends on other keys (a window inside the
    // duration): the parser's to check.
    if (k.decl.range.lo != d.range.lo || k.decl.range.lo_open != d.range.lo_open || k.decl.lo != d.lo) k.lo_agrees = false;
    if (k.decl.range.hi != d.range.hi || k.decl.range.hi_open != d.range.hi_open || k.decl.hi != d.hi) k.hi_agrees = false;
    for (const std::string& c : d.choices)
        if (std::find(k.decl.choices.begin(), k.decl.choices.end(), c) == k.decl.choices.end()) k.decl.choices.push_back(c);
}

void insert(Key& root, const KeyDeclaration& d) {
    if (d.kind == "asked") return;  // its kind is declared where the key is given (explore)
    const std::vector<std::string> s = segments(d.path);
    Key* at = &root;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (is_index(s[i]) && (at->kind == "objects" || at->kind == "raw" || at->kind.empty())) {
            // An element of an array the parser reads object by object.
            if (at->kind != "objects") at->kind = "objects";
            if (!at->element) at->element = std::make_unique<Key>();
            at = at->element.get();
            if (at->kind.empty()) at->kind = "object";
            continue;
        }
        if (at->kind == "raw" || at->kind.empty()) at->kind = "object";  // a raw value read as an object elsewhere
        at = &at->keys[s[i]];
        if (i + 1 == s.size()) merge(*at, d);
    }
}

// A value that may also be null (the parser's "absent").
json nullable(json type) { return json::array({std::move(type), "null"}); }

// A key's meaning by its path (array elements '*'), "" for none.
using Meaning = std::string (*)(const std::string& path);

// The key's meaning, and its unit where it has one ("dimensionless" for "1").
std::string description(const std::string& meaning, const std::string& unit) {
    const std::string u = unit.empty() ? "" : unit == "1" ? "dimensionless" : "in " + unit;
    return meaning.empty() ? u : u.empty() ? meaning : meaning + "; " + u;
}

json schema_of(const Key& k, const std::string& path, Meaning meaning) {
    const KeyDeclaration& d = k.decl;
    json s = json::object();
    auto with_default = [&] {
        if (k.fallback_agrees && !d.fallback.is_null()) s["default"] = d.fallback;
    };
    auto describe = [&](const std::string& unit) {
        if (const std::string text = description(meaning(path), unit); !text.empty()) s["description"] = text;
    };
    if (k.kind == "object" || k.kind == "objects") {
        json o = {{"type", nullable("object")}, {"additionalProperties", k.open}};
        json props = json::object();
        const Key& fields = k.kind == "objects" && k.element ? *k.element : k;
        const std::string inside = k.kind == "objects" ? path + "/*" : path;
        for (const auto& [name, child] : fields.keys) props[name] = schema_of(child, inside + "/" + name, meaning);
        o["properties"] = props;
        const std::string text = meaning(path);
        if (k.kind == "object") {
            if (!text.empty()) o["description"] = text;
            return o;
        }
        o["type"] = "object";
        json list = {{"type", nullable("array")}, {"items", o}};
        if (!text.empty()) list["description"] = text;
        return list;
    }
    if (k.kind == "number") {
        s["type"] = nullable("number");
        const Range& r = d.range;
        if (std::isfinite(r.lo) && k.lo_agrees) s[r.lo_open ? "exclusiveMinimum" : "minimum"] = r.lo;
        if (std::isfinite(r.hi) && k.hi_agrees) s[r.hi_open ? "exclusiveMaximum" : "maximum"] = r.hi;
        if (!k.unit_agrees) s["description"] = description(meaning(path), "the unit of the swept parameter");
        else describe(d.unit);
        with_default();
    } else if (k.kind == "integer") {
        s["type"] = nullable("integer");
        if (k.lo_agrees) s["minimum"] = d.lo;
        if (k.hi_agrees) s["maximum"] = d.hi;
        with_default();
    } else if (k.kind == "boolean") {
        s["type"] = nullable("boolean");
        with_default();
    } else if (k.kind == "choice") {
        json e = json(d.choices);
        e.push_back(nullptr);
        s["enum"] = e;
        with_default();
    } else if (k.kind == "text") {
        s["type"] = nullable("string");
    }
    if (!s.contains("description")) describe("");
    return s;  // raw: any JSON
}

// Each document's declarations, the first (outermost) document's apart from the others'.
struct Recorded {
    std::vector<KeyDeclaration> outer, inner;
};

// Records what parsing `doc` declares; returns the JSON pointer the parser refused, if it did.
template <class Parse>
std::string record(const json& doc, Parse parse, Recorded& into) {
    DeclarationRecording rec;
    std::string refused;
    try {
        parse(doc);
    } catch (const ConfigError& e) {
        refused = e.path();  // a variant the parser refuses: what it declared before still counts
    }
    if (rec.keys().empty()) return refused;
    const void* outer = rec.keys().front().document;
    for (const KeyDeclaration& d : rec.keys()) (d.document == outer ? into.outer : into.inner).push_back(d);
    return refused;
}

// A declared key's value in `doc`, or null where it (or a parent) is absent.
const json* value_at(const json& doc, const std::string& pointer) {
    const json::json_pointer p(pointer);
    return doc.contains(p) ? &doc.at(p) : nullptr;
}

// A number inside a declared range, for a required key a variant lacks.
double inside(const Range& r) {
    if (std::isfinite(r.lo) && std::isfinite(r.hi)) return 0.5 * (r.lo + r.hi);
    if (std::isfinite(r.lo)) return r.lo + 1.0;
    if (std::isfinite(r.hi)) return r.hi - 1.0;
    return 1.0;
}

// The seeds, and their variants that set a choice key one declared to another of its values
// (e.g. tube.model "fe", frequency_response.method "shooting"), or that give an optional object
// one declared but did not hold: a reader that looks into such an object only when it has keys
// (output.spectrum) declares them then; so does one that asks for a key (has()) before reading
// it (a 6-DOF tube's dofs.x). The object holds one key no reader knows (`probe`), so that it
// is not empty; the parser refuses it after reading the rest (or, where the key is a number,
// after declaring it). Where a variant stops at a required number it lacks (flow.fluidelastic's
// time_lag coefficients), the number is given one inside its range and the variant parsed
// again, so that the keys after it are declared too. Variants of variants down to kDepth, each
// (key, value) tried once per seed.
template <class Parse>
Recorded explore(const std::vector<json>& seeds, Parse parse) {
    constexpr int kDepth = 3, kRequiredFills = 8;
    const json probe = {{"hxtube_schema_probe", nullptr}};
    Recorded all;
    auto keep = [&](const Recorded& r) {
        all.outer.insert(all.outer.end(), r.outer.begin(), r.outer.end());
        all.inner.insert(all.inner.end(), r.inner.begin(), r.inner.end());
    };
    for (const json& seed : seeds) {
        Recorded first;
        record(seed, parse, first);
        keep(first);
        std::set<std::pair<std::string, std::string>> tried;
        std::vector<std::tuple<json, std::vector<KeyDeclaration>, int>> todo{{seed, first.outer, 0}};
        for (std::size_t at = 0; at < todo.size(); ++at) {
            const auto [doc, decls, depth] = todo[at];  // a copy: todo grows below
            for (const KeyDeclaration& d : decls) {
                std::vector<json> values;
                if (d.kind == "choice")
                    for (const std::string& v : d.choices) values.emplace_back(v);
                if ((d.kind == "object" || d.kind == "asked") && !value_at(doc, d.path)) values.push_back(probe);
                if (d.kind == "objects" && !value_at(doc, d.path)) values.push_back(json::array({probe}));
                for (const json& v : values) {
                    if (!tried.insert({d.path, v.dump()}).second) continue;
                    json variant = doc;
                    variant[json::json_pointer(d.path)] = v;
                    Recorded r;
                    std::string refused = record(variant, parse, r);
                    for (int fill = 0; fill < kRequiredFills && !refused.empty() && !value_at(variant, refused); ++fill) {
                        const auto lacked = std::find_if(r.outer.rbegin(), r.outer.rend(), [&](const KeyDeclaration& k) {
                            return k.path == refused && k.kind == "number";
                        });
                        if (lacked == r.outer.rend()) break;
                        variant[json::json_pointer(refused)] = inside(lacked->range);
                        keep(r);
                        r = Recorded{};
                        refused = record(variant, parse, r);
                    }
                    keep(r);
                    if (depth + 1 < kDepth) todo.emplace_back(std::move(variant), std::move(r.outer), depth + 1);
                }
            }
        }
    }
    return all;
}

json document_schema(const std::vector<KeyDeclaration>& decls, const std::string& title, Meaning meaning) {
    Key root;
    root.kind = "object";
    for (const KeyDeclaration& d : decls) insert(root, d);
    json s = schema_of(root, "", meaning);
    s["type"] = "object";
    s["title"] = title;
    return s;
}

// Keys that exclude another, which no variant that only adds keys reaches: each seed holding
// the first key also runs with it replaced by the others.
struct Alternative {
    const char* instead_of;
    std::vector<std::pair<const char*, double>> keys;
};
const std::vector<Alternative>& alternatives() {
    static const std::vector<Alternative> a{
        {"/flow/gap_velocity_m_per_s", {{"/flow/free_stream_velocity_m_per_s", 1.0}, {"/flow/pitch_ratio", 1.5}}},
    };
    return a;
}

std::vector<KeyDeclaration> run_declarations() {
    std::vector<json> seeds{json::object()};
    for (const std::string& name : shipped_config_names()) {
        const json doc = shipped_config(name);
        if (!is_sweep_config(doc)) seeds.push_back(doc);
        else if (doc.contains("base")) seeds.push_back(doc["base"]);
    }
    for (std::size_t i = 0, n = seeds.size(); i < n; ++i)
        for (const Alternative& a : alternatives()) {
            if (!value_at(seeds[i], a.instead_of)) continue;
            json alt = seeds[i];
            const json::json_pointer gone(a.instead_of);
            alt[gone.parent_pointer()].erase(gone.back());
            for (const auto& [key, value] : a.keys) alt[json::json_pointer(key)] = value;
            seeds.push_back(std::move(alt));
        }
    Recorded r = explore(seeds, [](const json& d) { parse_run_config(d); });
    r.outer.insert(r.outer.end(), r.inner.begin(), r.inner.end());
    return r.outer;
}

const char* const kDialect = "https://json-schema.org/draft/2020-12/schema";

}  // namespace

json run_config_schema() {
    json s = document_schema(run_declarations(), "hxtube run config", run_key_meaning);
    s["$schema"] = kDialect;
    s["description"] = "A run config of hxtube (docs/CONFIG.md), generated by `hxtube schema --config run` from what the "
                       "parser reads. SI units, the unit in each key's name; null or a missing key takes the default.";
    return s;
}

json sweep_config_schema() {
    // Each axis cut to two values: the parser declares the same keys, without building and
    // validating thousands of points per variant.
    std::vector<json> seeds;
    for (const std::string& name : shipped_config_names()) {
        json doc = shipped_config(name);
        if (!is_sweep_config(doc)) continue;
        if (doc.contains("axes") && doc["axes"].is_array())
            for (json& axis : doc["axes"]) {
                if (axis.contains("num") && axis["num"].is_number()) axis["num"] = std::min(axis["num"].get<double>(), 2.0);
                if (axis.contains("values") && axis["values"].is_array() && axis["values"].size() > 2)
                    axis["values"].erase(axis["values"].begin() + 2, axis["values"].end());
            }
        seeds.push_back(doc);
    }
    const Recorded r = explore(seeds, [](const json& d) { parse_sweep_config(d, "."); });
    json s = document_schema(r.outer, "hxtube sweep config", sweep_key_meaning);
    // The base is a run config: its schema, once.
    json run = document_schema(run_declarations(), "hxtube run config", run_key_meaning);
    s["$defs"]["run_config"] = run;
    s["properties"]["base"] = {{"$ref", "#/$defs/run_config"}};
    // Inlined before the parser reads the document (run/config_document.hpp): declared here.
    s["properties"]["base_config"] = {{"type", nullable("string")}, {"description", sweep_key_meaning("/base_config")}};
    s["$schema"] = kDialect;
    s["description"] = "A sweep config of hxtube (docs/SWEEPS.md), generated by `hxtube schema --config sweep` from what "
                       "the parser reads; its base is a run config.";
    return s;
}

}  // namespace hxtube
