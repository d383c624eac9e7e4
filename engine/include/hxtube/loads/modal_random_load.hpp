// A random load on a finite-element tube as the modal forces it drives: G xi(t), xi the load's
// independent unit processes (RandomLoad::mix) and G their modal gains (modes x processes).
//
// Interpolation is linear in the samples, so G xi(t) is the interpolant of the series G xi_k.
// The load keeps whichever series has fewer rows, the modal forces (a span's many processes
// onto fewer modes) or the processes themselves (a point load's one, G applied at each
// evaluation), stored sample by sample: an evaluation is one interpolation of four adjacent
// columns, where each process was interpolated on its own and its modal gains added (82 of each
// a stage in the multi-span example, docs/WEAR.md).
#pragma once

#include <Eigen/Core>

#include "hxtube/loads/random_force.hpp"
#include "hxtube/loads/random_load.hpp"

namespace hxtube {

class ModalRandomLoad {
public:
    // `gains`: modes x processes, the modal forces of a unit value of each process.
    ModalRandomLoad(const RandomLoad& load, const Eigen::MatrixXd& gains, double duration_s);

    // Adds the load's modal forces at time t to `modal_force`.
    void add_to(double t, Eigen::Ref<Eigen::VectorXd> modal_force) const;

private:
    double dt_;
    Eigen::MatrixXd series_;  // one column per sample: the modal forces, or the processes
    Eigen::MatrixXd gains_;   // modes x processes when the series are the processes; else empty
};

}  // namespace hxtube
