// What the config parsers ask for, key by key, as they read a document: the parsers are the one
// declaration of the config language, and the JSON Schema (config_schema) is made from what they
// declare while they read. Nothing is recorded unless a DeclarationRecording is alive on this thread.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_reader.hpp"

namespace hxtube {

struct KeyDeclaration {
    const void* document = nullptr;  // one per parsed document (its shared unit map)
    std::string path;                // JSON pointer, with the document's array indices
    // number, integer, boolean, choice, text, object, objects (an array of objects), raw (a
    // value the parser interprets itself: any JSON here), or asked (has() of an absent key: a
    // key the reader knows, of a kind it declares only when the key is there)
    std::string kind;
    std::string unit;
    nlohmann::json fallback;  // the default; null when there is none
    Range range;              // numbers
    std::int64_t lo = 0, hi = 0;  // integers
    std::vector<std::string> choices;
};

class DeclarationRecording {
public:
    DeclarationRecording();
    ~DeclarationRecording();
    DeclarationRecording(const DeclarationRecording&) = delete;
    DeclarationRecording& operator=(const DeclarationRecording&) = delete;
    const std::vector<KeyDeclaration>& keys() const { return keys_; }

private:
    friend void record_declaration(KeyDeclaration d);
    std::vector<KeyDeclaration> keys_;
    DeclarationRecording* outer_;
};

// Called by ConfigNode's readers; a no-op without a recording.
void record_declaration(KeyDeclaration d);
bool recording_declarations();

}  // namespace hxtube
