// Observer: a decimated time history of one support, column by column, in memory. Capacity for
// the planned rows is reserved up front, up to kReservedRows (a hostile duration must not
// allocate before it runs); beyond that the columns grow as they fill.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "hxtube/physics/support.hpp"

namespace hxtube {

struct HistoryColumn {
    std::string_view name, unit, description;
};

// Rows to reserve for `planned_steps` (planned_steps()) recorded every `every` steps.
inline std::size_t reserved_rows(double planned_steps, std::int64_t every) {
    constexpr double kReservedRows = 1 << 16;
    return static_cast<std::size_t>(std::clamp(planned_steps / static_cast<double>(every) + 2.0, 0.0, kReservedRows));
}

class History {
public:
    static constexpr std::array<HistoryColumn, 16> columns{{
        {"t", "s", "time"},
        {"y", "m", "tube centre's displacement from the hole centre, y"},
        {"z", "m", "tube centre's displacement from the hole centre, z"},
        {"vy", "m/s", "tube centre's velocity, y"},
        {"vz", "m/s", "tube centre's velocity, z"},
        {"Xw", "m", "support wall deflection (the contact's in contact, else the film's, eq. 9)"},
        {"zone", "1", "0 fluid, 1 transition, 2 full contact"},
        {"stick", "1", "1 while friction sticks, else 0"},
        {"Fn", "N", "normal force on the tube along the outward normal (> 0 is suction)"},
        {"Ft", "N", "tangential force on the tube (film shear and friction)"},
        {"Fy", "N", "support force on the tube, y"},
        {"Fz", "N", "support force on the tube, z"},
        {"vt", "m/s", "tangential velocity of the tube centre"},
        {"hx", "m", "film thickness of the eq. (9) balance, Cr - e + Xw_film"},
        {"Fa", "N", "axial friction force (tubes with an axial DOF)"},
        {"v_slip", "m/s", "speed of the tube's surface over the support at the contact"}}};

    // A column's position by name; an unknown name is a compile error where the call is
    // constant-evaluated (a throw cannot be), and throws otherwise.
    static constexpr std::size_t index(std::string_view name) {
        for (std::size_t i = 0; i < columns.size(); ++i)
            if (columns[i].name == name) return i;
        throw std::invalid_argument("no history column of that name");
    }

    History(std::int64_t every, double planned_steps) : every_(every < 1 ? 1 : every) {
        for (auto& c : data_) c.reserve(reserved_rows(planned_steps, every_));
    }

    // One support: the node's position and velocity relative to the hole centre.
    void record(double t, const Eigen::Vector2d& x, const Eigen::Vector2d& v, const SupportEval& s) {
        if (count_++ % every_ != 0) return;
        const std::array<double, columns.size()> row{
            t, x[0], x[1], v[0], v[1], s.Xw, static_cast<double>(s.zone),
            s.stick ? 1.0 : 0.0, s.Fn, s.Ft, s.F[0], s.F[1], s.vt, s.hx,
            s.Fa, s.v_slip};
        for (std::size_t i = 0; i < row.size(); ++i) data_[i].push_back(row[i]);
    }

    const std::vector<double>& column(std::size_t i) const { return data_[i]; }
    std::size_t size() const { return data_[0].size(); }

    // The largest difference of one column between two histories, sample by sample (infinite
    // when they differ in length): how far two runs of one problem drift apart.
    double max_change(const History& other, std::string_view name) const {
        const std::vector<double>&x = column(index(name)), &y = other.column(index(name));
        if (x.size() != y.size()) return std::numeric_limits<double>::infinity();
        double d = 0;
        for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
        return d;
    }

private:
    std::int64_t every_, count_ = 0;
    std::array<std::vector<double>, columns.size()> data_;
};

}  // namespace hxtube
