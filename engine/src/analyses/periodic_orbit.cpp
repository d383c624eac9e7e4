#include "hxtube/time/rk4.hpp"
#include "hxtube/analyses/periodic_orbit.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hxtube/loads/harmonic_load.hpp"
#include "hxtube/physics/support_geometry.hpp"
#include "hxtube/time/integrate.hpp"

namespace hxtube {

namespace {

RunSpec at_frequency(RunSpec spec, int excitation_index, double f) {
    spec.loads = at_frequency(std::move(spec.loads), excitation_index, f);
    return spec;
}

// The first time at or after 0 where the harmonic, at frequency f, is at its crest.
double crest_time(const Harmonic& h, double f) {
    const double crest = h.waveform == Harmonic::Waveform::sine ? 0.5 * std::numbers::pi : 0.0;
    const double turn = 2.0 * std::numbers::pi;
    const double phase = std::fmod(std::fmod(crest - h.phase_rad, turn) + turn, turn);
    return h.start_s + phase / (turn * f);
}

}  // namespace

bool half_period_symmetric(const RunSpec& base, int excitation_index) {
    if (!base.tube->capabilities().two_dof || !centrally_symmetric(base.support.geometry)) return false;
    const HarmonicLoad* drive = harmonic_at(base.loads, excitation_index);
    if (!drive || std::isfinite(drive->harmonic().duration_s)) return false;
    for (std::size_t i = 0; i < base.loads.size(); ++i)
        if (static_cast<int>(i) != excitation_index && (base.loads[i]->acts_in(0) || base.loads[i]->acts_in(1))) return false;
    return true;
}

PeriodMap::PeriodMap(const RunSpec& base, int excitation_index, double frequency_Hz, int steps_per_period, bool half_period)
    : sys_(make_tube_2dof(at_frequency(base, excitation_index, frequency_Hz))),
      half_(half_period && half_period_symmetric(base, excitation_index)),
      n_(half_ ? steps_per_period + steps_per_period % 2 : steps_per_period),
      f_(frequency_Hz),
      dt_(1.0 / (frequency_Hz * n_)),
      t0_(crest_time(harmonic(base.loads, excitation_index), frequency_Hz)),
      dir_(harmonic(base.loads, excitation_index).direction),
      scale_(sys_.typical_scale()) {}

PeriodResult PeriodMap::operator()(const OrbitStart& s) const {
    PeriodResult out;
    Trajectory<Tube2Dof> tr;
    tr.t = t0_;
    tr.x = s.x;
    tr.ev = sys_.evaluate(t0_, s.x, s.mem, dt_);
    tr.mem = sys_.commit(tr.ev);
    double lo = s.x[dir_], hi = s.x[dir_];
    auto observe = [&](const auto& smp) {
        lo = std::min(lo, smp.x[dir_]);
        hi = std::max(hi, smp.x[dir_]);
    };
    const Rk4<Tube2Dof> stepper;
    const int n = half_ ? n_ / 2 : n_;
    out.status = tr.ev.status();
    if (out.status == StepStatus::ok) {
        const IntegrateResult a = advance(sys_, stepper, tr, n - 1, dt_, observe);
        out.steps += a.steps;
        out.status = a.status;
    }
    out.mem_before_end = tr.mem;
    if (out.status == StepStatus::ok) {
        const IntegrateResult b = advance(sys_, stepper, tr, 1, dt_, observe);
        out.steps += b.steps;
        out.status = b.status;
    }
    out.x_end = tr.x;
    out.amplitude_m = 0.5 * (hi - lo);
    if (half_) {
        // The symmetric orbit's other half is this one reflected: its extremes are +-max(hi, -lo).
        out.x_end = -out.x_end;
        out.mem_before_end = out.mem_before_end.reflected();
        out.amplitude_m = std::max(hi, -lo);
    }
    return out;
}

namespace {

Eigen::Matrix4d differenced(const PeriodMap& map, const OrbitStart& at, const PeriodResult& nominal, double d,
                            std::int64_t& steps) {
    Eigen::Matrix4d M;
    for (int j = 0; j < 4; ++j) {
        OrbitStart p = at;
        p.x[j] += d * map.scale()[j];
        const PeriodResult r = map(p);
        steps += r.steps;
        if (r.status != StepStatus::ok) return Eigen::Matrix4d::Constant(NAN);
        M.col(j) = ((r.x_end - nominal.x_end).array() / map.scale().array()).matrix() / d;
    }
    return M;
}

// The largest multiplier of the period whose map has the Jacobian J.
double largest_multiplier(const Eigen::Matrix4d& J, int maps_per_period) {
    if (!J.allFinite()) return INFINITY;
    return std::pow(Eigen::EigenSolver<Eigen::Matrix4d>(J, false).eigenvalues().cwiseAbs().maxCoeff(), maps_per_period);
}

}  // namespace

// A column whose perturbed period meets a switch of the force law that the nominal one does not
// is off by the switch's effect / d: where the differences say unstable, they are taken again at
// 10 d (a tenth of that error, ten times the curvature's) and the less unstable kept. A true
// instability shows at both.
Eigen::Matrix4d map_jacobian(const PeriodMap& map, const OrbitStart& at, const PeriodResult& nominal,
                             const ShootingOptions& o, std::int64_t& steps) {
    const Eigen::Matrix4d J = differenced(map, at, nominal, o.fd_step, steps);
    const double mu = largest_multiplier(J, map.maps_per_period());
    if (is_stable(mu)) return J;
    const Eigen::Matrix4d wide = differenced(map, at, nominal, 10 * o.fd_step, steps);
    return largest_multiplier(wide, map.maps_per_period()) < mu ? wide : J;
}

double memory_mismatch(const SupportMemory& a, const SupportMemory& b, const Eigen::Vector4d& scale) {
    const double x = scale[0], v = scale[2];
    return std::max({std::abs(a.Xw_film - b.Xw_film) / x, std::abs(a.Xw_film_before - b.Xw_film_before) / x,
                     std::abs(a.Xw - b.Xw) / x, std::abs(a.Xw_film_dot - b.Xw_film_dot) / v,
                     std::abs(a.Xw_film_dot_before - b.Xw_film_dot_before) / v, std::abs(a.Xw_dot - b.Xw_dot) / v});
}

PeriodIterate period_iterate(const OrbitStart& start, const PeriodResult& period, const Eigen::Vector4d& scale, double tol) {
    PeriodIterate it;
    it.g = ((period.x_end - start.x).array() / scale.array()).matrix();
    const double gmax = it.g.cwiseAbs().maxCoeff();
    it.residual = std::max(gmax, memory_mismatch(start.mem, period.mem_before_end, scale));
    it.next = it.residual <= tol ? PeriodIterate::Next::converged
              : gmax <= tol      ? PeriodIterate::Next::memory_only
                                 : PeriodIterate::Next::correct;
    return it;
}

void floquet(PeriodicOrbit& orbit, int maps_per_period) {
    if (!orbit.jacobian.allFinite()) {
        orbit.monodromy.setConstant(NAN);
        orbit.multipliers.setConstant(NAN);
        orbit.max_multiplier = NAN;
        return;
    }
    orbit.monodromy = maps_per_period == 2 ? Eigen::Matrix4d(orbit.jacobian * orbit.jacobian) : orbit.jacobian;
    // The squares of DP's eigenvalues rather than those of DP^2: a real one stays exactly real.
    orbit.multipliers = Eigen::EigenSolver<Eigen::Matrix4d>(orbit.jacobian, false).eigenvalues();
    if (maps_per_period == 2) orbit.multipliers = orbit.multipliers.array().square().matrix();
    orbit.max_multiplier = orbit.multipliers.cwiseAbs().maxCoeff();
}

bool breaks_symmetry(const Eigen::Matrix4d& half_period_jacobian) {
    if (!half_period_jacobian.allFinite()) return false;
    const Eigen::Vector4cd eigenvalues = Eigen::EigenSolver<Eigen::Matrix4d>(half_period_jacobian, false).eigenvalues();
    for (const auto& l : eigenvalues)
        if (l.imag() == 0 && l.real() < 0 && !is_stable(l.real() * l.real())) return true;
    return false;
}

// Forward differences of step d resolve a multiplier to about d (the map's curvature) plus the
// map's roughness over d (periodic_orbit.hpp): 1e-2 is above both at the default step.
bool is_stable(double max_multiplier) { return max_multiplier < 1.0 + 1e-2; }

PeriodicOrbit find_periodic_orbit(const PeriodMap& map, OrbitStart guess, const ShootingOptions& o) {
    PeriodicOrbit out;
    out.start = std::move(guess);
    const Eigen::Array4d scale = map.scale().array();
    Eigen::Matrix4d J;  // d(x(T) - x(0)) / d x(0), scaled
    bool have_J = false;
    Eigen::Vector4d g_prev = Eigen::Vector4d::Zero(), du_prev = Eigen::Vector4d::Zero();
    for (out.iterations = 0; out.iterations <= o.max_newton; ++out.iterations) {
        out.period = map(out.start);
        out.steps += out.period.steps;
        if (out.period.status != StepStatus::ok) return out;
        const PeriodIterate step = period_iterate(out.start, out.period, map.scale(), o.newton_tol);
        const Eigen::Vector4d& g = step.g;
        out.residual = step.residual;
        if (step.next == PeriodIterate::Next::converged) {
            out.converged = true;
            break;
        }
        if (out.iterations == o.max_newton) break;
        if (step.next == PeriodIterate::Next::memory_only) {
            out.start.mem = out.period.mem_before_end;
            du_prev.setZero();
            continue;
        }
        if (!have_J || out.iterations % 4 == 0 || du_prev.squaredNorm() == 0) {
            // Fresh differences at the start and every fourth iteration, Broyden's between.
            J = map_jacobian(map, out.start, out.period, o, out.steps) - Eigen::Matrix4d::Identity();
            if (!J.allFinite()) return out;
            have_J = true;
        } else {
            broyden_update(J, g, g_prev, du_prev);
        }
        const Eigen::Vector4d du = -J.partialPivLu().solve(g);
        if (!du.allFinite()) return out;
        out.start.x += (du.array() * scale).matrix();
        out.start.mem = out.period.mem_before_end;
        g_prev = g;
        du_prev = du;
    }
    if (!out.converged) return out;
    out.jacobian = map_jacobian(map, out.start, out.period, o, out.steps);
    floquet(out, map.maps_per_period());
    return out;
}

}  // namespace hxtube
