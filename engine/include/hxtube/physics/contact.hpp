// Solid contact between tube and support: Hunt-Crossley normal force, the roughness-zone blend
// weight, impact-angle friction and Coulomb friction with a sticking state.
#pragma once

#include <Eigen/Core>

#include "hxtube/core/parameters.hpp"

namespace hxtube {

// eq. (2) with |Xw| in the damping term: identical under compression, but does not feed energy
// in while the wall is pulled toward the tube (Xw < 0), see docs/CONTACT.md.
inline double hunt_crossley(double K, double beta, double Xw, double Xw_dot) {
    return -K * Xw - 1.5 * beta * K * (Xw < 0 ? -Xw : Xw) * Xw_dot;
}

// eq. (12): Oden-Martins smooth step of the gap h, 0 at h = hs + hr (first asperity contact),
// 1 at h = hs (full contact), zero slope at both ends. The sign of g is the one that matches the
// text ("gradually take the solid friction into consideration"), not the printed one.
double roughness_blend(double h, double hs, double hr);

// eq. (4): kinetic friction from the impact angle theta_i between the approach velocity vn and
// the normal, at contact onset; `slip_speed` is the speed of the contact point in the contact
// plane (circumferential and axial).
double impact_angle_friction(const FrictionParams& p, double vn, double slip_speed);

// Friction in the contact plane: component 0 circumferential (along t), 1 axial (along X).
struct FrictionForce {
    Eigen::Vector2d F = Eigen::Vector2d::Zero();  // N
    bool stick = false;
};

// Karnopp stick-slip friction with a 2-D slip velocity. Inside the band |v_slip| < v_c the
// friction is the force that holds the contact point (f_stick), while that is within
// mu_s mu_k |Fn|; otherwise it is kinetic, opposing the slip velocity outside the band and the
// holding force inside it (no chatter). A tube without axial freedom has v_slip and f_stick on
// the t axis, and this is the 1-D model exactly.
FrictionForce stick_slip_friction(const FrictionParams& p, double mu_k, double Fn_abs,
                                  const Eigen::Vector2d& v_slip, const Eigen::Vector2d& f_stick);

}  // namespace hxtube
