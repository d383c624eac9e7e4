#include "hxtube/support_geometry.hpp"

#include <cmath>
#include <numbers>

namespace hxtube {

const std::vector<SupportType>& support_types() {
    static const std::vector<SupportType> t{
        {"circular", SupportGeometry::circular, true, false, "drilled hole with a squeeze film"},
        {"dry_circular", SupportGeometry::circular, false, false, "drilled hole, contact and friction only"},
        {"flat_bar", SupportGeometry::flat_bar, false, true, "a pair of flat anti-vibration bars, contact only"},
    };
    return t;
}

const SupportType* find_support_type(const std::string& name) {
    for (const SupportType& t : support_types())
        if (name == t.name) return &t;
    return nullptr;
}

Eigen::Vector2d bar_normal(const SupportParams& s) {
    return {std::cos(s.bar_normal_deg * std::numbers::pi / 180.0), std::sin(s.bar_normal_deg * std::numbers::pi / 180.0)};
}

WallGap wall_gap(SupportGeometry geometry, const Eigen::Vector2d& normal, const Eigen::Vector2d& x) {
    WallGap g;
    switch (geometry) {
        case SupportGeometry::flat_bar: {
            const double d = x.dot(normal);
            g.e = std::abs(d);
            g.n = d >= 0 ? normal : Eigen::Vector2d(-normal);
            break;
        }
        case SupportGeometry::circular:
            g.e = x.norm();
            // At e = 0 the film is isotropic (eq. 18), so any normal is right.
            if (g.e > 0) g.n = x / g.e;
            break;
    }
    return g;
}

}  // namespace hxtube
