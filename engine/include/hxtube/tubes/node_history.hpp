// Observer: decimated displacement histories of chosen nodes of a finite-element tube, from the
// modal coordinates (u = Phi_node q). Capacity is reserved as for History.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hxtube/observers/history.hpp"
#include "hxtube/tubes/fe_tube.hpp"

namespace hxtube {

class NodeHistory {
public:
    static constexpr std::array<HistoryColumn, 7> columns{{
        {"t", "s", "time"},
        {"x", "m", "node displacement, axial"},
        {"y", "m", "node displacement, y"},
        {"z", "m", "node displacement, z"},
        {"rx", "rad", "node rotation about x (torsion)"},
        {"ry", "rad", "node rotation about y"},
        {"rz", "rad", "node rotation about z"}}};

    NodeHistory(const FeTube& tube, int node, std::int64_t every, double planned_steps)
        : node_(node), rows_(tube.node_rows(node)), every_(every < 1 ? 1 : every) {
        for (auto& c : data_) c.reserve(reserved_rows(planned_steps, every_));
    }

    template <class Modal>
    void record(double t, const Modal& q) {
        if (count_++ % every_ != 0) return;
        const Eigen::Matrix<double, 6, 1> u = rows_ * q;
        data_[0].push_back(t);
        for (int i = 0; i < 6; ++i) data_[static_cast<std::size_t>(i + 1)].push_back(u[i]);
    }

    int node() const { return node_; }
    const std::vector<double>& column(std::size_t i) const { return data_[i]; }
    std::size_t size() const { return data_[0].size(); }

private:
    int node_;
    FeTube::Row6 rows_;
    std::int64_t every_, count_ = 0;
    std::array<std::vector<double>, columns.size()> data_;
};

}  // namespace hxtube
