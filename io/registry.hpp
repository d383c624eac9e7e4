// A registry filled at static initialisation (analyses, tube models, loads): named entries in
// their declared order. An entry type has `name` and `order`.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace hxtube {

template <class Entry>
class Registry {
public:
    // Function-local, so that registrations from any translation unit's static initialisation
    // find it constructed.
    static Registry& instance() {
        static Registry r;
        return r;
    }

    // Returns true so that a registration can initialise a namespace constant.
    bool add(Entry e, const char* kind) {
        if (find(e.name)) throw std::logic_error(std::string(kind) + " \"" + e.name + "\" registered twice");
        // In order, after any of the same order (insertion, not a sort: no temporary buffers
        // during static initialisation).
        const auto at = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& x) { return x.order > e.order; });
        entries_.insert(at, std::move(e));
        return true;
    }
    const std::vector<Entry>& entries() const { return entries_; }
    const Entry* find(const std::string& name) const {
        const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& x) { return x.name == name; });
        return it == entries_.end() ? nullptr : &*it;
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const Entry& e : entries_) out.push_back(e.name);
        return out;
    }

private:
    std::vector<Entry> entries_;
};

#define HXTUBE_REGISTRY_CAT2(a, b) a##b
#define HXTUBE_REGISTRY_CAT(a, b) HXTUBE_REGISTRY_CAT2(a, b)
// A file-local constant whose initialisation registers `entry`.
#define HXTUBE_REGISTER_ENTRY(Entry, kind, ...)                                               \
    [[maybe_unused]] static const bool HXTUBE_REGISTRY_CAT(hxtube_registered_, __LINE__) = \
        ::hxtube::Registry<Entry>::instance().add(Entry{__VA_ARGS__}, kind)

}  // namespace hxtube
