#include "config_declarations.hpp"

namespace hxtube {

namespace {
thread_local DeclarationRecording* active = nullptr;
}

DeclarationRecording::DeclarationRecording() : outer_(active) { active = this; }
DeclarationRecording::~DeclarationRecording() { active = outer_; }

bool recording_declarations() { return active != nullptr; }

void record_declaration(KeyDeclaration d) {
    if (active) active->keys_.push_back(std::move(d));
}

}  // namespace hxtube
