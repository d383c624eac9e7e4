#include "hxtube/loads/modal_random_load.hpp"

#include "hxtube/core/invariant.hpp"
#include "hxtube/physics/beam_fe.hpp"

namespace hxtube {

ModalRandomLoad::ModalRandomLoad(const RandomLoad& load, const Eigen::MatrixXd& gains, double duration_s) {
    const Eigen::Index processes = gains.cols();
    HXTUBE_INVARIANT(processes == load.mix.cols() && processes > 0, "a gain for each of the load's processes");
    HXTUBE_INVARIANT(gains.rows() <= kMaxModes, "no more modes than a finite-element tube has");
    const bool modal = gains.rows() < processes;
    for (Eigen::Index j = 0; j < processes; ++j) {
        // Every process has the load's PSD, hence one sampling and one length.
        const RandomForce xi(load.force.reseeded(static_cast<std::uint64_t>(j)), duration_s);
        const Eigen::Map<const Eigen::RowVectorXd> x(xi.samples().data(), static_cast<Eigen::Index>(xi.samples().size()));
        if (j == 0) {
            dt_ = xi.sample_interval_s();
            series_ = Eigen::MatrixXd::Zero(modal ? gains.rows() : processes, x.size());
        }
        if (modal) series_.noalias() += gains.col(j) * x;
        else series_.row(j) = x;
    }
    if (!modal) gains_ = gains;
}

void ModalRandomLoad::add_to(double t, Eigen::Ref<Eigen::VectorXd> modal_force) const {
    const Eigen::Index n = series_.cols();
    const auto [i, s] = sample_position(t, dt_);
    auto column = [&](std::int64_t k) { return series_.col(static_cast<Eigen::Index>(periodic_index(k, n))); };
    // At most kMaxModes rows either way (fewer modes than processes, or fewer processes).
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModes, 1> value(series_.rows());
    catmull_rom(column(i - 1), column(i), column(i + 1), column(i + 2), s, value);
    if (gains_.size() == 0) modal_force += value;
    else modal_force.noalias() += gains_ * value;
}

}  // namespace hxtube
