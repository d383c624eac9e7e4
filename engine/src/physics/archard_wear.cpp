#include "hxtube/physics/archard_wear.hpp"

#include <cmath>
#include <limits>

namespace hxtube {

double flat_scar_volume_m3(double R, double w, double d) {
    return w * (R * R * std::acos(1 - d / R) - (R - d) * std::sqrt(d * (2 * R - d)));
}

WearLife archard_wear(const ArchardWearParams& p, double wear_work_rate_W, double tube_radius_m, double land_width_m) {
    constexpr double kYear_s = 365.25 * 86400;
    WearLife out;
    out.volume_rate_m3_per_s = p.coefficient_per_Pa * wear_work_rate_W;
    const double depth = p.wall_loss_fraction * p.wall_thickness_m;
    const double t = flat_scar_volume_m3(tube_radius_m, land_width_m, depth) / out.volume_rate_m3_per_s;
    out.years_to_wall_loss = out.volume_rate_m3_per_s > 0 ? t / kYear_s : std::numeric_limits<double>::infinity();
    out.depth_rate_m_per_s = out.volume_rate_m3_per_s > 0 ? depth / t : 0.0;
    return out;
}

}  // namespace hxtube
