#include "work_precision.hpp"

#include <algorithm>
#include <cmath>

#include "hxtube/core/invariant.hpp"
#include "stopwatch.hpp"

namespace hxtube {

std::string scheme_label(const SchemeTraits& t) { return t.paper ? std::string(t.name) + " (paper)" : t.name; }

namespace {

const SchemeTraits& reference_scheme() {
    const auto& all = schemes();
    const auto it = std::find_if(all.begin(), all.end(), [](const SchemeTraits& t) { return t.reference; });
    HXTUBE_INVARIANT(it != all.end(), "the scheme table names a reference");
    return *it;
}

// One transient run with the trajectory sampled every `sample_s`, by cubic Hermite
// interpolation between accepted steps (exact at the steps; fixed steps land on the samples).
struct Measured {
    RunResult run;
    std::vector<Eigen::Vector2d> samples;
    double newton_per_evaluation = 0;
    std::int64_t evaluations = 0;
};

Measured measure(const RunSpec& spec, double sample_s) {
    Measured m;
    const Tube2Dof sys = make_tube_2dof(spec);
    std::int64_t newton = 0, accepted = 0;
    m.samples.reserve(static_cast<std::size_t>(spec.integration.duration_s / sample_s) + 2);
    ImpactMetricsOptions mo;
    mo.clearance_m = spec.support.clearance_m;
    mo.roughness_entry_radius_m = spec.support.clearance_m - spec.support.hs() - spec.support.hr();
    ImpactMetricsObserver metrics(mo);
    double t_prev = 0, next_sample = 0;
    Tube2Dof::State x_prev = Tube2Dof::State::Zero(), d_prev = Tube2Dof::State::Zero();
    auto observe = [&](const auto& s) {
        metrics(s);
        newton += s.ev.support.newton_iterations;
        ++accepted;
        const double tol = 1e-9 * sample_s;
        while (next_sample <= s.t + tol) {
            if (s.dt == 0 || std::abs(next_sample - s.t) <= tol) {
                m.samples.push_back(s.x.template head<2>());
            } else {
                const double h = s.t - t_prev, u = (next_sample - t_prev) / h;
                const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
                const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
                m.samples.push_back(h00 * x_prev.head<2>() + h10 * h * d_prev.head<2>() +
                                    h01 * s.x.template head<2>() + h11 * h * s.ev.dxdt.template head<2>());
            }
            next_sample += sample_s;
        }
        t_prev = s.t;
        x_prev = s.x;
        d_prev = s.ev.dxdt;
    };
    m.run.integration = integrate_run(sys, spec.initial, spec.integration, observe);
    m.run.metrics = metrics.result();
    m.newton_per_evaluation = static_cast<double>(newton) / static_cast<double>(std::max<std::int64_t>(1, accepted));
    m.evaluations = m.run.integration.evaluations;
    return m;
}

double rel(double x, double ref) { return std::abs(x - ref) / std::max(std::abs(ref), 1e-300); }

void compare(WorkPrecisionPoint& p, const Measured& m, const Measured& ref) {
    const ImpactMetrics &a = m.run.metrics, &b = ref.run.metrics;
    p.peak_normal = rel(a.max_normal_force_N, b.max_normal_force_N);
    p.peak_tangential = rel(a.max_tangential_force_N, b.max_tangential_force_N);
    p.wear = rel(a.wear_work_rate_W, b.wear_work_rate_W);
    if (!a.impacts.empty() && !b.impacts.empty()) {
        p.entry_time_s = std::abs(a.impacts[0].start_s - b.impacts[0].start_s);
        p.exit_time_s = std::abs(a.impacts[0].start_s + a.impacts[0].duration_s - b.impacts[0].start_s - b.impacts[0].duration_s);
    }
    const std::size_t n = std::min(m.samples.size(), ref.samples.size());
    double num = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        num += (m.samples[i] - ref.samples[i]).squaredNorm();
        scale = std::max(scale, ref.samples[i].norm());
    }
    p.trajectory_l2 = n ? std::sqrt(num / static_cast<double>(n)) / scale : NAN;
}

RunSpec with_scheme(RunSpec r, Scheme s, double dt, double rtol) {
    r.keep_history = false;
    r.integration.scheme = s;
    r.integration.dt_s = dt;
    r.integration.rtol = rtol;
    return r;
}

// Every setting of the grid: `measure_point(run spec, point)` fills in a point's time and errors.
// The adaptive scheme's error follows its tolerance, not its largest step, so it runs over rtol.
template <class Measure>
void for_each_setting(const RunSpec& spec0, const WorkPrecisionGrid& g, WorkPrecisionCase& c, Measure&& measure_point) {
    auto add = [&](const SchemeTraits& t, double dt, double rtol) {
        WorkPrecisionPoint p;
        p.scheme = scheme_label(t);
        p.dt_s = dt;
        if (t.adaptive) p.rtol = rtol;
        measure_point(with_scheme(spec0, t.scheme, dt, rtol), p);
        c.points.push_back(p);
    };
    for (const SchemeTraits& t : schemes()) {
        if (t.adaptive)
            for (double rtol : g.rtols) add(t, g.adaptive_max_step_s, rtol);
        else
            for (double dt : g.dts) add(t, dt, spec0.integration.rtol);
    }
}

// The reference run at the grid's reference tolerance and at half of it.
template <class Run>
auto reference_pair(const RunSpec& spec0, const WorkPrecisionGrid& g, WorkPrecisionCase& c, Run&& run) {
    const Scheme s = reference_scheme().scheme;
    c.reference_scheme = reference_scheme().name;
    c.reference_dt_s = g.adaptive_max_step_s;
    c.reference_rtol = g.reference_rtol;
    return std::pair{run(with_scheme(spec0, s, g.adaptive_max_step_s, g.reference_rtol)),
                     run(with_scheme(spec0, s, g.adaptive_max_step_s, g.reference_rtol / 2))};
}

}  // namespace

WorkPrecisionCase work_precision_transient(const std::string& name, const RunSpec& spec0, const WorkPrecisionGrid& g,
                                           int repeats) {
    WorkPrecisionCase c;
    c.name = name;
    // The dense trajectory is compared every coarsest step.
    const double sample_s = std::max(*std::max_element(g.dts.begin(), g.dts.end()), g.adaptive_max_step_s);
    // Named references, not a structured binding: clang 14 cannot capture those in a lambda.
    const auto refs = reference_pair(spec0, g, c, [&](const RunSpec& r) { return measure(r, sample_s); });
    const Measured& ref = refs.first;
    WorkPrecisionPoint self;
    compare(self, ref, refs.second);
    c.reference_self_change = std::max({self.peak_normal, self.peak_tangential, self.wear});
    for_each_setting(spec0, g, c, [&](const RunSpec& r, WorkPrecisionPoint& p) {
        Measured m;
        p.cpu_s = min_seconds(repeats, [&] { m = measure(r, sample_s); });
        p.force_evaluations = m.evaluations;
        p.newton_per_evaluation = m.newton_per_evaluation;
        if (m.run.ok()) compare(p, m, ref);
    });
    return c;
}

WorkPrecisionCase work_precision_frequency(const std::string& name, const RunSpec& spec0,
                                           const FrequencyResponseOptions& o, const WorkPrecisionGrid& g, int repeats) {
    WorkPrecisionCase c;
    c.name = name;
    const auto refs = reference_pair(spec0, g, c, [&](const RunSpec& r) { return frequency_response(r, o); });
    const FrequencyResponse &ref = refs.first, &ref2 = refs.second;
    c.reference_self_change = std::max(rel(ref2.zeta, ref.zeta), rel(ref2.resonant_frequency_Hz, ref.resonant_frequency_Hz));
    for_each_setting(spec0, g, c, [&](const RunSpec& r, WorkPrecisionPoint& p) {
        FrequencyResponse fr;
        p.cpu_s = min_seconds(repeats, [&] { fr = frequency_response(r, o); });
        p.force_evaluations = fr.evaluations;
        p.zeta = rel(fr.zeta, ref.zeta);
        p.resonance = rel(fr.resonant_frequency_Hz, ref.resonant_frequency_Hz);
    });
    return c;
}

double cpu_at_error(const WorkPrecisionCase& c, const std::string& scheme, double WorkPrecisionPoint::*error,
                    double target) {
    std::vector<const WorkPrecisionPoint*> pts;
    for (const WorkPrecisionPoint& p : c.points)
        if (p.scheme == scheme && std::isfinite(p.*error) && p.*error > 0) pts.push_back(&p);
    std::sort(pts.begin(), pts.end(), [](auto* a, auto* b) { return a->cpu_s < b->cpu_s; });
    if (!pts.empty() && pts[0]->*error <= target) return pts[0]->cpu_s;  // there at its cheapest point
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double e0 = pts[i]->*error, e1 = pts[i + 1]->*error;
        if ((e0 - target) * (e1 - target) <= 0 && e0 != e1) {
            const double w = (std::log(target) - std::log(e0)) / (std::log(e1) - std::log(e0));
            return std::exp(std::log(pts[i]->cpu_s) + w * (std::log(pts[i + 1]->cpu_s) - std::log(pts[i]->cpu_s)));
        }
    }
    return NAN;
}

}  // namespace hxtube
