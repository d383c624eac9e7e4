// The paper's 6-DOF test tube, eq. (21): one mass-damper-spring per DOF (x, y, z, rx, ry, rz) of
// the support node, the squeeze film on Y and Z only, friction at the contact point on all six.
// A System like Tube2Dof; with x, rx, ry and rz held it is Tube2Dof to the last bit.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>

#include "hxtube/loads/load.hpp"
#include "hxtube/physics/beam_fe.hpp"
#include "hxtube/physics/support.hpp"

namespace hxtube {

// Per DOF, in the order x, y, z, rx, ry, rz: mass (kg, or kg m^2 for a rotation), stiffness
// (N/m, N m/rad) and damping (N s/m, N m s/rad). A held DOF stays at rest.
struct Tube6DofParams {
    std::array<double, 6> mass{}, stiffness{}, damping{};
    std::array<bool, 6> held{};
};

// The support at the middle of a simply supported span (docs/CONTACT.md, "6-DOF tube"): each DOF
// is the first mode of the span that moves it, normalised to unit amplitude there. `zeta` is
// the damping ratio of every DOF (the paper's "additional constant damping factor").
Tube6DofParams simply_supported_midspan(const TubeSection& section, double span_m, double zeta);

class Tube6Dof {
public:
    using State = Eigen::Matrix<double, 12, 1>;  // u (x, y, z, rx, ry, rz), then u'
    using Memory = SupportMemory;
    struct Evaluation {
        State dxdt;
        SupportEval support;
        StepStatus status() const { return support.status; }
    };

    Tube6Dof(const Tube6DofParams& p, Support support, AppliedLoads loads);

    Evaluation evaluate(double t, const State& x, const Memory& mem, double h) const;
    static Memory commit(const Evaluation& ev) {
        return Support::commit(ev.support, ev.dxdt.segment<2>(7));
    }
    // An accepted state, for the loads with a past (integrate.hpp, `accepted`).
    StepStatus accept(double t, const State& x) const { return loads_.accept(t, {x.segment<2>(1), x.segment<2>(7)}); }
    // The (y, z) frequencies its loads see (lumped_load_target).
    static Eigen::Vector2d natural_frequencies(const Tube6DofParams& p);
    unsigned mode(const Evaluation& ev) const { return support_.mode(ev.support); }
    // The supports' evaluations and memories, for a stepper that integrates their walls (ArkImex).
    static std::span<const SupportEval> supports(const Evaluation& ev) { return {&ev.support, 1}; }
    static std::span<SupportEval> supports(Evaluation& ev) { return {&ev.support, 1}; }
    static std::span<SupportMemory> supports(Memory& m) { return {&m, 1}; }
    double wall_error(const Evaluation& ev) const { return support_.wall_error(ev.support); }
    // As Tube2Dof's: the clearance (as an angle at the tube's radius for rotations) and the
    // speed of such an orbit at the lateral frequency; zero at a held DOF.
    State typical_scale() const;
    static State state_from_yz(const Eigen::Vector4d& yz_state);
    // The support node's (y, z, vy, vz): state_from_yz's inverse.
    static Eigen::Vector4d yz_of(const State& x) { return {x[1], x[2], x[7], x[8]}; }

private:
    Tube6DofParams p_;
    std::array<double, 6> inv_mass_{};  // 0 at held DOF
    Support support_;
    AppliedLoads loads_;
};

}  // namespace hxtube
