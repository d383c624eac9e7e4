#include "hxtube/physics/contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hxtube {

double roughness_blend(double h, double hs, double hr) {
    const double g = std::clamp((2.0 * hs + hr - 2.0 * h) / hr, -1.0, 1.0);
    return 0.5 + 0.5 * (2.0 - std::abs(g)) * g;
}

double impact_angle_friction(const FrictionParams& p, double vn, double slip_speed) {
    // An onset without approach (vn <= 0: grazing, or pulled on by suction) has theta_i = 90 deg.
    if (vn <= 0) return p.mu0;
    const double theta_deg = std::atan2(std::abs(slip_speed), vn) * 180.0 / std::numbers::pi;
    return p.mu0 * std::min(theta_deg / p.full_angle_deg, 1.0);
}

FrictionForce stick_slip_friction(const FrictionParams& p, double mu_k, double Fn_abs,
                                  const Eigen::Vector2d& v_slip, const Eigen::Vector2d& f_stick) {
    const double kinetic = mu_k * Fn_abs;
    const double speed = v_slip.norm();
    if (speed >= p.stick_velocity_m_per_s) return {-kinetic * (v_slip / speed), false};
    const double hold = f_stick.norm();
    if (hold <= p.static_over_kinetic * kinetic) return {f_stick, true};
    return {kinetic * (f_stick / hold), false};
}

}  // namespace hxtube
