// The shooting method of the frequency response: the branch of periodic orbits over the band by
// pseudo-arclength continuation (Keller; Allgower & Georg, ch. 2), in u = (x(0) / scale,
// f / f_unit) with f_unit = band / (num - 1), so that the arclength weighs a grid step in
// frequency like a typical-scale change of the orbit. Each point: a secant predictor (the
// first from the Jacobian's null vector), then Newton on [x(T) - x(0) = 0; secant . (u -
// u_predicted) = 0] with the previous point's Jacobian and Broyden updates; at the converged
// orbit, fresh finite differences give the Jacobian and the monodromy (Floquet multipliers).
// The peak and the half-power points are then located on the branch by root finding in
// frequency (parabolic steps for the peak, regula falsi for the crossings), each new point an
// orbit found at that frequency from its neighbours' interpolation.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "hxtube/analyses/frequency_response.hpp"
#include "hxtube/analyses/half_power.hpp"

namespace hxtube {

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat45 = Eigen::Matrix<double, 4, 5>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// The secant's turn per continuation step: aimed at, and the most accepted (radians).
constexpr double kTargetTurn_rad = 0.15, kMaxTurn_rad = 0.4;
// The relative change of the orbit's amplitude per step: aimed at, and the most accepted. The
// branch's points only carry the corrector from one to the next (the peak and the half-power
// points are found by root finding between them), so they may lie far apart: closer ones cost
// periods and leave zeta where it is (docs/RESULTS.md, "What made shooting this accurate").
constexpr double kTargetChange = 0.2, kMaxChange = 0.5;
// The continuation's first step after a (re)start and its smallest, in max_arclength_step;
// the smallest the turn and change control aims at (below it, the secant's turn is mostly the
// corrector's noise, and steps chosen by it would not get round a sharp fold: the shorter
// ones come from halving where the corrector fails).
constexpr double kFirstStepFraction = 0.25, kMinStepFraction = 1e-3, kMinTurnStepFraction = 1e-2;
// A restart past where the corrector failed: this many grid steps on.
constexpr double kRestartOffset = 0.1;
// Halvings of the interval where a branch ends in a jump (kRestartOffset): to 1/160 grid step.
constexpr int kJumpBisections = 4;
// The peak's parabolic steps: the smallest span of their three points (grid steps), the most
// a vertex may lie above the largest point (relative), and the most new orbits they place.
constexpr double kPeakSpan = 0.02, kPeakLift = 0.01;
constexpr int kPeakSteps = 6;
// A vertex within this fraction of its span from the middle point has settled: an orbit there
// would all but coincide with that point.
constexpr double kPeakSettled = 1e-3;
// The peak's orbits are found to a hundredth of Newton's tolerance: on a flat top (a response
// held at the clearance) the amplitudes' scatter at the tolerance moves the vertex by a
// fraction of a hertz (docs/RESULTS.md, "At 3 N the top is flat").
constexpr double kPeakTighter = 1e-2;
// A path point within this fraction of the half-power level is the crossing: on a resonance's
// flank (dA/df = A / (2 zeta f_res) there) it is within that fraction of the half-power bandwidth.
constexpr double kCrossingTol = 1e-5;
// The most new orbits one crossing's regula falsi places, a bound on its cost: past it, the
// last interpolation is the crossing.
constexpr int kCrossingSteps = 6;
// A real multiplier is past -1 (period doubling) only beyond this margin: not one at -1 to
// within the differenced monodromy's accuracy.
constexpr double kPeriodDoublingMargin = 1e-4;

// |b - a| relative to the larger (0 for two zeros: a branch at rest).
double relative_change(double a, double b) { return a == b ? 0.0 : std::abs(b - a) / std::max(a, b); }

struct BranchPoint {
    double s = 0;       // arclength
    int segment = 0;    // a time-marched restart begins a new segment: no interpolation across
    Vec5 u = Vec5::Zero();
    OrbitStart start;
    FrequencyPoint point;
    Mat45 J = Mat45::Zero();        // d G / d u, G = (x(T) - x(0)) / scale
    Vec5 tangent = Vec5::Zero();
    double min_real_multiplier = NAN;  // a real multiplier below -1: period doubling
    bool breaks_symmetry = false;      // half-period map: unstable to asymmetric orbits
    int iterations = 0;                // Newton's, to find it
};

class Continuation {
public:
    Continuation(const RunSpec& base, const FrequencyResponseOptions& o, bool half_period)
        : base_(base), o_(o), n_(steps_per_period(base, o)), half_(half_period),
          f_unit_((o.f_stop_Hz - o.f_start_Hz) / std::max(1, o.num - 1)),
          scale_(map_at(o.f_start_Hz).scale()) {}

    FrequencyResponse run();

private:
    // Follows the branch from the band's start until it leaves the band (upward, or downward
    // past lowest_Hz after a fold), restarting past where the corrector fails.
    void follow_branch();
    // A restart past the end of the last segment; whether it landed on the branch (not
    // time-marched).
    bool restart_past_end();
    // The resonance and half-power points on the path an upward sweep follows, zeta on the
    // downward one's, and the folds.
    void measure_branch(FrequencyResponse& fr);
    // The branch as a curve, the points' bifurcations, the counts and the status.
    void report_branch(FrequencyResponse& fr) const;

    PeriodMap map_at(double f) const { return PeriodMap(base_, o_.excitation_index, f, n_, half_); }
    double f_of(const Vec5& u) const { return u[4] * f_unit_; }
    Eigen::Vector4d x_of(const Vec5& u) const { return (u.head<4>().array() * scale_.array()).matrix(); }
    Vec5 u_of(const Eigen::Vector4d& x, double f) const {
        Vec5 u;
        u << (x.array() / scale_.array()).matrix(), f / f_unit_;
        return u;
    }

    // The Jacobian, multipliers and tangent at a converged point (oriented along `previous`).
    bool linearise(BranchPoint& p, const PeriodResult& nominal, const Vec5& previous);
    std::optional<BranchPoint> step(const BranchPoint& last, double& ds);
    void trace_back(std::size_t restart, double stop_above_Hz);
    double locate_jump(const BranchPoint& end, double f_jump);
    // How far down a branch is followed past a fold: a band's width below the band.
    double lowest_Hz() const { return o_.f_start_Hz - (o_.f_stop_Hz - o_.f_start_Hz); }
    // The index of the first point of the segment that point i is in.
    std::size_t segment_start(std::size_t i) const {
        while (i > 0 && branch_[i - 1].segment == branch_[i].segment) --i;
        return i;
    }
    // Corrects the prediction onto the branch within the hyperplane normal to `tau` through it,
    // to Newton's tolerance times `tighter`.
    std::optional<BranchPoint> correct(const Vec5& u_pred, const Vec5& tau, const Mat45& J0,
                                       const SupportMemory& mem, double reach, double tighter = 1);
    BranchPoint make_point(const Vec5& u, const OrbitStart& start, const PeriodResult& r, int iterations);
    // A branch point by Newton at fixed frequency from `from` (the configured start, or the last
    // point's state where the corrector failed), time-marched first if Newton fails there; a
    // time-marched point if it fails after that too.
    BranchPoint restart_at(double f, Trajectory<Tube2Dof> from, double s, bool& on_branch);
    // Inserts a branch point between neighbours i and i + 1 at the fraction w of the way in
    // frequency (to Newton's tolerance times `tighter`); its index, or none where the corrector fails.
    std::optional<std::size_t> insert_between(std::size_t i, double w, double tighter = 1);

    std::vector<std::size_t> upward_path() const;
    std::vector<std::size_t> downward_path() const;
    std::vector<std::size_t> path(bool upward) const { return upward ? upward_path() : downward_path(); }
    // The points of a path, in its order.
    ResponseCurve curve_of(const std::vector<std::size_t>& path) const;
    // Path neighbours j, j + 1 that are branch neighbours too (not the two ends of a fold's jump).
    static bool adjacent(const std::vector<std::size_t>& path, std::size_t j) { return path[j] + 1 == path[j + 1]; }
    // eq. (22) on the path an upward (or downward) sweep follows, refined with new orbits.
    HalfPower measure(bool upward);
    void locate_peak(bool upward, HalfPower& m);
    double locate_crossing(bool upward, double level, bool below);
    void locate_folds(FrequencyResponse& fr) const;

    const RunSpec& base_;
    const FrequencyResponseOptions& o_;
    int n_;
    bool half_;
    double f_unit_;
    Eigen::Vector4d scale_;
    std::vector<BranchPoint> branch_;
    std::int64_t steps_ = 0;
    int fallbacks_ = 0;
    std::vector<double> jumps_up_Hz_;  // where a rising segment ended and its restart jumped
    StepStatus status_ = StepStatus::ok;
};

BranchPoint Continuation::make_point(const Vec5& u, const OrbitStart& start, const PeriodResult& r, int iterations) {
    BranchPoint p;
    p.u = u;
    p.start = start;
    p.point.frequency_Hz = f_of(u);
    p.point.amplitude_m = r.amplitude_m;
    p.point.steady = true;
    p.point.method = "shooting";
    p.iterations = iterations;
    return p;
}

bool Continuation::linearise(BranchPoint& p, const PeriodResult& nominal, const Vec5& previous) {
    const double f = f_of(p.u);
    const PeriodMap map = map_at(f);
    PeriodicOrbit orbit;
    orbit.jacobian = map_jacobian(map, p.start, nominal, o_.shooting, steps_);
    const double df = o_.shooting.fd_step;
    const PeriodResult shifted = map_at(f + df * f_unit_)(p.start);
    steps_ += shifted.steps;
    if (!orbit.jacobian.allFinite() || shifted.status != StepStatus::ok) return false;
    floquet(orbit, map.maps_per_period());
    p.breaks_symmetry = map.maps_per_period() == 2 && breaks_symmetry(orbit.jacobian);
    p.J.leftCols<4>() = orbit.jacobian - Eigen::Matrix4d::Identity();
    p.J.col(4) = ((shifted.x_end - nominal.x_end).array() / scale_.array()).matrix() / df;
    p.point.max_multiplier = orbit.max_multiplier;
    p.point.stable = is_stable(orbit.max_multiplier) ? 1 : 0;
    for (const auto& m : orbit.multipliers)
        if (std::abs(m.imag()) < 1e-9 * std::max(1.0, std::abs(m)))
            p.min_real_multiplier = std::isnan(p.min_real_multiplier) ? m.real() : std::min(p.min_real_multiplier, m.real());
    // The tangent: the null vector of J, fixed in length and sign by previous . tangent = 1.
    Mat5 A;
    A.topRows<4>() = p.J;
    A.row(4) = previous.transpose();
    Vec5 rhs = Vec5::Zero();
    rhs[4] = 1;
    const Vec5 t = A.fullPivLu().solve(rhs);
    if (!t.allFinite() || t.norm() == 0) return false;
    p.tangent = t.normalized();
    return true;
}

std::optional<BranchPoint> Continuation::correct(const Vec5& u_pred, const Vec5& tau, const Mat45& J0,
                                                 const SupportMemory& mem, double reach, double tighter) {
    const std::int64_t steps_before = steps_;
    Vec5 u = u_pred;
    Mat45 J = J0;
    Eigen::Vector4d g_prev = Eigen::Vector4d::Zero();
    Vec5 du_prev = Vec5::Zero();
    OrbitStart start{x_of(u), mem};
    for (int it = 0; it <= o_.shooting.max_newton; ++it) {
        start.x = x_of(u);
        const PeriodResult r = map_at(f_of(u))(start);
        steps_ += r.steps;
        if (r.status != StepStatus::ok) return std::nullopt;
        const PeriodIterate step = period_iterate(start, r, scale_, tighter * o_.shooting.newton_tol);
        const Eigen::Vector4d& g = step.g;
        if (step.next == PeriodIterate::Next::converged) {
            BranchPoint p = make_point(u, start, r, it);
            if (!linearise(p, r, tau)) return std::nullopt;
            p.point.cycles = static_cast<int>((steps_ - steps_before) / n_);
            return p;
        }
        if (step.next == PeriodIterate::Next::memory_only) {
            start.mem = r.mem_before_end;
            du_prev.setZero();
            continue;
        }
        if (du_prev.squaredNorm() > 0) broyden_update(J, g, g_prev, du_prev);
        Mat5 A;
        A.topRows<4>() = J;
        A.row(4) = tau.transpose();
        Vec5 rhs;
        rhs << -g, -tau.dot(u - u_pred);
        const Vec5 du = A.partialPivLu().solve(rhs);
        // A corrector that runs far from its prediction is heading for another branch.
        if (!du.allFinite() || (u + du - u_pred).norm() > reach) return std::nullopt;
        u += du;
        start.mem = r.mem_before_end;
        g_prev = g;
        du_prev = du;
    }
    return std::nullopt;
}

BranchPoint Continuation::restart_at(double f, Trajectory<Tube2Dof> from, double s, bool& on_branch) {
    const std::int64_t steps_before = steps_;
    const PeriodMap map = map_at(f);
    // Newton from `start`, then the point's linearisation, the branch followed upward.
    auto shoot = [&](const OrbitStart& start) -> std::optional<BranchPoint> {
        const PeriodicOrbit orbit = find_periodic_orbit(map, start, o_.shooting);
        steps_ += orbit.steps;
        if (!orbit.converged) return std::nullopt;
        BranchPoint p = make_point(u_of(orbit.start.x, f), orbit.start, orbit.period, orbit.iterations);
        p.s = s;
        Vec5 up = Vec5::Zero();
        up[4] = 1;
        if (!linearise(p, orbit.period, up)) return std::nullopt;
        p.point.cycles = static_cast<int>((steps_ - steps_before) / n_);
        return p;
    };
    on_branch = true;
    if (std::optional<BranchPoint> p = shoot(OrbitStart{from.x, from.mem})) return std::move(*p);
    // Newton failed: time-march to the steady state and try again from there.
    SettledFrequency settled = settle_frequency(base_, o_, f, std::move(from), map.start_time_s());
    steps_ += settled.run.steps;
    ++fallbacks_;
    if (settled.run.status != StepStatus::ok) status_ = settled.run.status;
    else if (std::optional<BranchPoint> p = shoot(OrbitStart{settled.end.x, settled.end.mem})) return std::move(*p);
    on_branch = false;
    BranchPoint p;
    p.s = s;
    p.u = u_of(settled.end.x, f);
    p.start = OrbitStart{settled.end.x, settled.end.mem};
    p.point = settled.point;
    p.point.method = "time_marching";
    return p;
}

std::optional<std::size_t> Continuation::insert_between(std::size_t i, double w, double tighter) {
    const BranchPoint& a = branch_[i];
    const BranchPoint& b = branch_[i + 1];
    if (a.segment != b.segment || a.point.method != "shooting" || b.point.method != "shooting") return std::nullopt;
    // At the interpolated frequency, as a stepped sine would be (the hyperplane f = const):
    // between neighbours on a part of the branch that does not fold, the orbit there is one.
    Vec5 at_f = Vec5::Zero();
    at_f[4] = 1;
    const Vec5 u_pred = (1 - w) * a.u + w * b.u;
    std::optional<BranchPoint> p = correct(u_pred, at_f, w < 0.5 ? a.J : b.J, w < 0.5 ? a.start.mem : b.start.mem,
                                           (b.u - a.u).norm(), tighter);
    if (!p) return std::nullopt;
    p->s = a.s + w * (b.s - a.s);
    p->segment = a.segment;
    p->tangent = (b.u - a.u).normalized();
    branch_.insert(branch_.begin() + static_cast<std::ptrdiff_t>(i + 1), std::move(*p));
    return i + 1;
}

// The points an upward stepped sine would follow: those above every earlier frequency (past a
// fold it jumps, and the branch is its again only beyond the fold's frequency).
std::vector<std::size_t> Continuation::upward_path() const {
    std::vector<std::size_t> out;
    double f_max = -INFINITY;
    for (std::size_t i = 0; i < branch_.size(); ++i)
        if (branch_[i].point.frequency_Hz > f_max) {
            f_max = branch_[i].point.frequency_Hz;
            out.push_back(i);
        }
    return out;
}

std::vector<std::size_t> Continuation::downward_path() const {
    std::vector<std::size_t> out;
    double f_min = INFINITY;
    for (std::size_t i = branch_.size(); i-- > 0;)
        if (branch_[i].point.frequency_Hz < f_min) {
            f_min = branch_[i].point.frequency_Hz;
            out.push_back(i);
        }
    std::reverse(out.begin(), out.end());
    return out;
}

ResponseCurve Continuation::curve_of(const std::vector<std::size_t>& path) const {
    ResponseCurve c;
    for (std::size_t i : path) c.add(branch_[i].point.frequency_Hz, branch_[i].point.amplitude_m);
    return c;
}

HalfPower Continuation::measure(bool upward) {
    HalfPower m;
    if (path(upward).size() < kHalfPowerMinPoints) {
        m.status = "too few frequencies";
        return m;
    }
    locate_peak(upward, m);
    if (!(m.peak_amplitude_m > 0)) {
        m.status = "no response (zero amplitude)";
        return m;
    }
    const double level = half_power_level(m.peak_amplitude_m);
    m.low_Hz = locate_crossing(upward, level, true);
    m.high_Hz = locate_crossing(upward, level, false);
    set_damping_ratio(m);
    return m;
}

// The peak: parabolic steps in frequency through the largest point and its neighbours, each to
// a new orbit at the vertex, while the three span more than kPeakSpan grid steps: the
// amplitudes scatter by up to ~1e-4 relative (Newton's tolerance over 1 - the multiplier, near
// 1 at a lightly damped resonance), which three closer points would turn into any vertex. A
// vertex above the largest point by more than kPeakLift is such an artefact, and the largest
// point is kept; so it is when kPeakSteps new orbits have not settled the vertex (a flat top,
// whose vertices wander with the scatter).
void Continuation::locate_peak(bool upward, HalfPower& m) {
    for (int it = 0;; ++it) {
        const std::vector<std::size_t> p = path(upward);
        const ResponseCurve c = curve_of(p);
        const std::size_t k = highest(c);
        m.resonant_frequency_Hz = c.f_Hz[k];
        m.peak_amplitude_m = c.amplitude_m[k];
        if (it == kPeakSteps || k == 0 || k + 1 == p.size() || !adjacent(p, k - 1) || !adjacent(p, k)) return;
        const std::optional<std::pair<double, double>> vertex = vertex_at(c, k);
        if (!vertex || vertex->second > (1 + kPeakLift) * m.peak_amplitude_m) return;
        const auto [fv, yv] = *vertex;
        m.resonant_frequency_Hz = fv;
        m.peak_amplitude_m = yv;
        const double span = c.f_Hz[k + 1] - c.f_Hz[k - 1];
        if (span < kPeakSpan * f_unit_ || std::abs(fv - c.f_Hz[k]) < kPeakSettled * span) return;
        const std::size_t j = fv < c.f_Hz[k] ? k - 1 : k;
        if (!insert_between(p[j], (fv - c.f_Hz[j]) / (c.f_Hz[j + 1] - c.f_Hz[j]), kPeakTighter)) return;
    }
}

// The half-power crossing below (or above) the peak between path neighbours, located by regula
// falsi in frequency on new orbits; NaN where the path stays above `level` to its end.
double Continuation::locate_crossing(bool upward, double level, bool below) {
    for (int it = 0;; ++it) {
        const std::vector<std::size_t> p = path(upward);
        const ResponseCurve c = curve_of(p);
        const std::optional<std::size_t> j = half_power_interval(c, highest(c), level, below);
        if (!j) return NAN;
        const double tol = kCrossingTol * level;
        if (std::abs(c.amplitude_m[*j] - level) <= tol) return c.f_Hz[*j];
        if (std::abs(c.amplitude_m[*j + 1] - level) <= tol) return c.f_Hz[*j + 1];
        const Crossing x = crossing(c, *j, level);
        if (!adjacent(p, *j) || it >= kCrossingSteps || !insert_between(p[*j], x.w)) return x.f_Hz;
    }
}

// Folds: the tangent's frequency component changes sign between neighbours of one segment;
// the fold frequency is the vertex of the parabola through the extreme point and its neighbours.
// A segment that ends going down in frequency ended at a turn it could not pass (a corner such
// as the grazing of an impacting branch, where the corrector finds no orbit on either side of
// its hyperplane): the turn is a downward fold there (run() restarts on the other branch). An
// upward fold the corrector could not pass is where run() located the jump (jumps_up_Hz_).
void Continuation::locate_folds(FrequencyResponse& fr) const {
    // An upward sweep meets the lowest of the upward folds on its path first.
    auto upward_fold = [&](double f) {
        ++fr.folds;
        fr.fold_upward_Hz = std::isnan(fr.fold_upward_Hz) ? f : std::min(fr.fold_upward_Hz, f);
    };
    for (double f : jumps_up_Hz_) upward_fold(f);
    auto downward_fold = [&](double f) {
        ++fr.folds;
        fr.fold_downward_Hz = f;
    };
    for (std::size_t i = 1; i + 1 < branch_.size(); ++i) {
        const BranchPoint &a = branch_[i - 1], &b = branch_[i], &c = branch_[i + 1];
        if (a.segment == b.segment && b.segment != c.segment && b.point.method == "shooting" &&
            a.point.method == "shooting" && b.point.frequency_Hz < a.point.frequency_Hz) {
            downward_fold(b.point.frequency_Hz);
            continue;
        }
        if (a.segment != c.segment || b.point.method != "shooting") continue;
        const double fa = a.point.frequency_Hz, fb = b.point.frequency_Hz, fc = c.point.frequency_Hz;
        const bool maximum = fb > fa && fb >= fc, minimum = fb < fa && fb <= fc;
        if (!maximum && !minimum) continue;
        const double s[3] = {a.s, b.s, c.s};
        const double y[3] = {maximum ? fa : -fa, maximum ? fb : -fb, maximum ? fc : -fc};
        const auto [sv, fv] = parabola_vertex(s, y);
        const double f_fold = std::isnan(fv) ? fb : (maximum ? fv : -fv);
        if (minimum) {
            downward_fold(f_fold);
            continue;
        }
        upward_fold(f_fold);
    }
}

// One continuation step from `last` along its tangent: the next point, its secant as its
// tangent, and ds adapted for the step after; none where the corrector fails at ds_min.
std::optional<BranchPoint> Continuation::step(const BranchPoint& last, double& ds) {
    const double ds_min = kMinStepFraction * o_.max_arclength_step;
    std::optional<BranchPoint> next;
    double angle = 0, change = 0;
    while (ds >= ds_min) {
        next = correct(last.u + ds * last.tangent, last.tangent, last.J, last.start.mem, 2 * ds);
        // The step follows the curve: the secant turns by at most kMaxTurn a step.
        if (next) {
            angle = std::acos(std::clamp((next->u - last.u).normalized().dot(last.tangent), -1.0, 1.0));
            change = relative_change(last.point.amplitude_m, next->point.amplitude_m);
        }
        if (next && ((angle <= kMaxTurn_rad && change <= kMaxChange) || ds < 2 * ds_min)) break;
        next.reset();
        ds *= 0.5;
    }
    if (!next) return next;
    next->s = last.s + (next->u - last.u).norm();
    next->segment = last.segment;
    // The secant predicts the next point: unlike the null vector of the differenced Jacobian it
    // carries none of the differences' error.
    next->tangent = (next->u - last.u).normalized();
    // Toward kTargetTurn and kTargetChange a step, by at most 1.5x; shorter when Newton needed
    // many iterations.
    ds *= std::clamp(std::min(kTargetTurn_rad / std::max(angle, 1e-12), kTargetChange / std::max(change, 1e-12)), 0.5, 1.5);
    if (next->iterations >= 5) ds *= 0.7;
    ds = std::clamp(ds, kMinTurnStepFraction * o_.max_arclength_step, o_.max_arclength_step);
    return next;
}

Trajectory<Tube2Dof> trajectory_of(const OrbitStart& start) {
    Trajectory<Tube2Dof> tr;
    tr.ev.dxdt.setZero();  // settle_frequency re-evaluates the start
    tr.x = start.x;
    tr.mem = start.mem;
    return tr;
}

// Where the branch through `end` ceases between its frequency and f_jump, at which Newton from
// it found an orbit of another size: near a fold whose orbits Newton cannot resolve (the map's
// noise there lies above its tolerance), as an upward stepped sine finds it, by time marching
// from the last orbit that persists, halving the interval kJumpBisections times.
double Continuation::locate_jump(const BranchPoint& end, double f_jump) {
    double lo = end.point.frequency_Hz, hi = f_jump;
    Trajectory<Tube2Dof> from = trajectory_of(end.start);
    for (int k = 0; k < kJumpBisections; ++k) {
        const double f = 0.5 * (lo + hi);
        SettledFrequency settled = settle_frequency(base_, o_, f, from, map_at(f).start_time_s());
        steps_ += settled.run.steps;
        if (settled.run.status != StepStatus::ok) break;
        if (relative_change(end.point.amplitude_m, settled.point.amplitude_m) <= kMaxChange) {
            lo = f;
            from = std::move(settled.end);
        } else {
            hi = f;
        }
    }
    return 0.5 * (lo + hi);
}

// The branch a restart landed on, followed back down in frequency from it: the part the
// upward continuation jumped over, which a downward sweep follows until it ends (at a fold or
// a corner), or until, round a fold, it is back above stop_above_Hz, the fold the forward pass
// turned at or jumped from. Placed before `restart` in branch order, in its segment, so that
// the branch reads continuously along its arclength.
void Continuation::trace_back(std::size_t restart, double stop_above_Hz) {
    std::vector<BranchPoint> leg;
    BranchPoint from = branch_[restart];
    from.tangent = -from.tangent;
    double ds = kFirstStepFraction * o_.max_arclength_step;
    while (static_cast<int>(branch_.size() + leg.size()) < o_.max_branch_points) {
        std::optional<BranchPoint> next = step(leg.empty() ? from : leg.back(), ds);
        if (!next) break;
        const double f = next->point.frequency_Hz;
        leg.push_back(std::move(*next));
        // Below the band by a band's width, or round the turn and above the forward pass's fold:
        // the rest of the branch is the forward pass's.
        if (f < lowest_Hz() || f > stop_above_Hz) break;
    }
    for (BranchPoint& p : leg) {
        p.s = 2 * branch_[restart].s - p.s;  // arclength measured back from the restart
        p.tangent = -p.tangent;
    }
    std::reverse(leg.begin(), leg.end());
    branch_.insert(branch_.begin() + static_cast<std::ptrdiff_t>(restart), std::make_move_iterator(leg.begin()),
                   std::make_move_iterator(leg.end()));
}

void Continuation::follow_branch() {
    // The first orbit: Newton from the configured start (a nearly linear response off
    // resonance converges in a step or two), time-marched first if that fails.
    const Tube2Dof start_sys = make_tube_2dof(base_);
    bool on_branch = false;
    branch_.push_back(restart_at(o_.f_start_Hz, start_trajectory(start_sys, base_.initial, 0.0, base_.integration.initial_wall),
                                 0.0, on_branch));
    double ds = kFirstStepFraction * o_.max_arclength_step;
    auto inside = [&](double f) { return f < o_.f_stop_Hz && f > lowest_Hz(); };
    while (status_ == StepStatus::ok && inside(branch_.back().point.frequency_Hz) &&
           static_cast<int>(branch_.size()) < o_.max_branch_points) {
        if (on_branch)
            if (std::optional<BranchPoint> next = step(branch_.back(), ds)) {
                branch_.push_back(std::move(*next));
                continue;
            }
        on_branch = restart_past_end();
        ds = kFirstStepFraction * o_.max_arclength_step;
    }
}

// The corrector failed at the smallest step (or the last point was time-marched): kRestartOffset
// grid steps on, from the last state, time-marched if Newton fails there, in a new segment.
// Falling, the branch is past a fold it turned at and has met a turn it cannot pass (a corner,
// such as the grazing of an impacting branch); above that fold only the other branch is left, so
// the restart is above the fold, from the fold's orbit, and the other branch is traced back down
// from there to its own end.
bool Continuation::restart_past_end() {
    const BranchPoint& last = branch_.back();
    const std::size_t first = segment_start(branch_.size() - 1);
    const bool falling = branch_.size() - 1 > first &&
                         last.point.frequency_Hz < branch_[branch_.size() - 2].point.frequency_Hz;
    const BranchPoint end = falling ? *std::max_element(branch_.begin() + static_cast<std::ptrdiff_t>(first), branch_.end(),
                                                        [](const BranchPoint& a, const BranchPoint& b) {
                                                            return a.point.frequency_Hz < b.point.frequency_Hz;
                                                        })
                                    : last;
    const double f = std::min(end.point.frequency_Hz + kRestartOffset * f_unit_, o_.f_stop_Hz);
    bool on_branch = false;
    BranchPoint p = restart_at(f, trajectory_of(end.start), last.s + 1.0, on_branch);
    p.segment = last.segment + 1;  // the last point is in the newest segment: trace_back inserts before it
    branch_.push_back(std::move(p));
    if (!on_branch) return false;
    if (falling) {
        trace_back(branch_.size() - 1, end.point.frequency_Hz);
    } else if (branch_.size() - 2 > first &&
               relative_change(end.point.amplitude_m, branch_.back().point.amplitude_m) > kMaxChange) {
        // Rising and landing on an orbit of another size: the branch turned back at a fold (or a
        // corner) the corrector could not pass, and the upward sweep jumps there.
        jumps_up_Hz_.push_back(locate_jump(end, f));
        trace_back(branch_.size() - 1, end.point.frequency_Hz);
    }
    return true;
}

void Continuation::measure_branch(FrequencyResponse& fr) {
    set_half_power(fr, measure(true));
    fr.zeta_downward = measure(false).zeta;
    locate_folds(fr);
}

void Continuation::report_branch(FrequencyResponse& fr) const {
    for (const BranchPoint& b : branch_) {
        FrequencyPoint q = b.point;
        q.arclength = b.s;
        fr.curve.push_back(q);
        if (b.min_real_multiplier < -1.0 - kPeriodDoublingMargin && std::isnan(fr.period_doubling_Hz))
            fr.period_doubling_Hz = q.frequency_Hz;
        if (b.breaks_symmetry && std::isnan(fr.symmetry_breaking_Hz)) fr.symmetry_breaking_Hz = q.frequency_Hz;
    }
    fr.fallbacks = fallbacks_;
    fr.status = status_;
    fr.steps = steps_;
    fr.evaluations = 4 * steps_;  // RK4: four a step (first same as last)
    if (fr.status == StepStatus::ok && fr.zeta_status == "ok" && fallbacks_ > 0 &&
        std::any_of(fr.curve.begin(), fr.curve.end(), [](const FrequencyPoint& q) { return !q.steady; }))
        fr.zeta_status = "no steady state at some frequency";
}

FrequencyResponse Continuation::run() {
    follow_branch();
    FrequencyResponse fr;
    if (status_ == StepStatus::ok) measure_branch(fr);
    report_branch(fr);
    return fr;
}

}  // namespace

// On the half-period map where the system is symmetric (periodic_orbit.hpp): the branch of
// symmetric orbits, which is the whole period's too.
FrequencyResponse shooting_response(const RunSpec& base, const FrequencyResponseOptions& o) {
    return Continuation(base, o, o.shooting.half_period_symmetry && half_period_symmetric(base, o.excitation_index)).run();
}

}  // namespace hxtube
