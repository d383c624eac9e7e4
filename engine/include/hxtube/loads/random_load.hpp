// A stationary random force on a tube: on a lumped tube at its node; on a finite-element tube at
// one node, or per unit length over a span with a spatial correlation length (docs/RANDOM.md
// "On the finite-element tube").
//
// A span's nodal forces are F_i = sum_j mix_ij xi_j(t), xi_j independent realisations of the
// PSD: their cross-spectra are then S(f) C_ij with C_ij = l_i l_j exp(-|x_i - x_j| / lambda)
// (l_i each node's tributary length), the lumped form of a line load whose coherence decays
// exponentially with distance. Projected on the modes this is the joint acceptance of the
// literature (Au-Yang 2001, ch. 9): a correlation length long against the span excites the
// modes as a uniform load would, a short one as uncorrelated points.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hxtube/loads/load.hpp"
#include "hxtube/loads/random_force.hpp"
#include "hxtube/physics/beam_fe.hpp"

namespace hxtube {

class RandomLoad final : public Load {
public:
    RandomForceSpec force;  // direction, PSD (N^2/Hz at a node; (N/m)^2/Hz over a span), seed
    std::vector<int> nodes;
    Eigen::MatrixXd mix;    // nodes x nodes: the nodal forces from independent unit processes

    RandomLoad(RandomForceSpec f, std::vector<int> n, Eigen::MatrixXd m)
        : force(std::move(f)), nodes(std::move(n)), mix(std::move(m)) {}

    bool periodic() const override { return false; }
    bool acts_in(int direction) const override { return force.direction == direction; }
    std::shared_ptr<const Load> reseeded(std::uint64_t stream) const override;
    // On a lumped tube one realisation of the force at its node; on a finite-element tube the
    // modal forces of the nodes' processes (modal_random_load.hpp).
    std::unique_ptr<AppliedLoad> apply(const LoadTarget& tube, double duration_s) const override;
};

RandomLoad point_load(const RandomForceSpec& f, int node);

// The nodes with x in [x0_m, x1_m] (x along the tube from node 0), each carrying the part of
// the span nearer to it than to the other span nodes. Throws std::invalid_argument if the span holds no node.
RandomLoad span_load(const BeamModel& beam, const RandomForceSpec& f, double x0_m, double x1_m,
                     double correlation_length_m);

}  // namespace hxtube

namespace hxtube {

// The random forces among a run's loads.
std::vector<const RandomLoad*> random_loads(const Loads& loads);
// Whether every random load can be realised over duration_s within numerics::kMaxRandomSamples.
bool random_loads_realisable(const Loads& loads, double duration_s);

}  // namespace hxtube
