#include "hxtube/analyses/random_response.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hxtube/core/invariant.hpp"
#include "hxtube/observers/contact_measures.hpp"
#include "hxtube/observers/step_integral.hpp"
#include "hxtube/time/integrate.hpp"

namespace hxtube {

namespace {

// What one batch adds to each statistic's numerator and denominator.
struct Batch {
    double time = 0;                      // s
    double y2 = 0, z2 = 0;                // integral of y^2, z^2 (m^2 s)
    double impacts = 0, peak = 0, peak2 = 0, largest = 0;  // impacts started here, their peaks
    double contact_time = 0, impulse = 0, slip2 = 0;       // over contact: s, N s, m^2/s
    double wear = 0;                      // J
};

// One statistic: sum a / sum b over batches, optionally its square root (an RMS), with what it
// is called and means. The one declaration of the statistics: the estimator pools them by it,
// and the sweep's columns and the targets' names come from it (random_statistics()).
struct Ratio {
    double Batch::*a;
    double Batch::*b;
    bool root;
    RandomStatistic s;
};

constexpr double Batch::*kTime = &Batch::time;
using RS = RandomStatistics;

const std::array<Ratio, 11>& ratios() {
    static const std::array<Ratio, 11> r{{
        {&Batch::y2, kTime, true, {"rms_displacement_y_m", "m", "RMS displacement of the support node in y", &RS::rms_displacement_y_m}},
        {&Batch::z2, kTime, true, {"rms_displacement_z_m", "m", "RMS displacement of the support node in z", &RS::rms_displacement_z_m}},
        {nullptr, kTime, true,
         {"rms_displacement_radial_m", "m", "RMS radial displacement sqrt(<y^2 + z^2>)", &RS::rms_displacement_radial_m}},
        {&Batch::impacts, kTime, false, {"impact_rate_per_s", "1/s", "contacts begun per second", &RS::impact_rate_per_s}},
        {&Batch::peak, &Batch::impacts, false,
         {"mean_impact_force_N", "N", "mean peak contact force per impact", &RS::mean_impact_force_N}},
        {&Batch::peak2, &Batch::impacts, true,
         {"rms_impact_force_N", "N", "RMS of the impacts' peak contact forces", &RS::rms_impact_force_N}},
        {&Batch::largest, nullptr, false,
         {"peak_impact_force_N", "N", "mean over batches of the batch's largest impact peak (batch_s long)",
          &RS::peak_impact_force_N}},
        {&Batch::contact_time, kTime, false,
         {"contact_time_fraction", "1", "fraction of time in contact", &RS::contact_time_fraction}},
        {&Batch::impulse, &Batch::contact_time, false,
         {"mean_contact_force_N", "N", "mean compressive contact force while in contact", &RS::mean_contact_force_N}},
        {&Batch::slip2, &Batch::contact_time, true,
         {"rms_sliding_velocity_m_per_s", "m/s", "RMS sliding speed while in contact", &RS::rms_sliding_velocity_m_per_s}},
        {&Batch::wear, kTime, false,
         {"wear_work_rate_W", "W", "time mean of the contact force times the sliding speed", &RS::wear_work_rate_W}},
    }};
    return r;
}

// A ratio's numerator in a batch (the radial mean square is y^2 + z^2; the peak statistic's
// denominator is one per batch, the mean of batch maxima).
double numerator(const Ratio& r, const Batch& b) { return r.a ? b.*r.a : b.y2 + b.z2; }
double denominator(const Ratio& r, const Batch& b) { return r.b ? b.*r.b : 1.0; }

// Batches merged `m` at a time (a trailing incomplete group dropped).
std::vector<Batch> merged(const std::vector<Batch>& base, std::size_t m) {
    std::vector<Batch> out(base.size() / m);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = 0; j < m; ++j) {
            const Batch& s = base[i * m + j];
            Batch& d = out[i];
            d.time += s.time; d.y2 += s.y2; d.z2 += s.z2;
            d.impacts += s.impacts; d.peak += s.peak; d.peak2 += s.peak2;
            d.largest = m == 1 ? s.largest : d.largest + s.largest / static_cast<double>(m);
            d.contact_time += s.contact_time; d.impulse += s.impulse; d.slip2 += s.slip2; d.wear += s.wear;
        }
    return out;
}

struct RatioEstimate {
    double mean = 0, se = 0, lag1 = 0;  // of the ratio; lag-1 autocorrelation of its residuals
};

RatioEstimate estimate(const Ratio& r, const std::vector<Batch>& batches) {
    RatioEstimate e;
    const auto k = static_cast<double>(batches.size());
    double sa = 0, sb = 0;
    for (const Batch& b : batches) { sa += numerator(r, b); sb += denominator(r, b); }
    if (sb <= 0) return {NAN, NAN, 0};
    e.mean = sa / sb;
    std::vector<double> d;
    for (const Batch& b : batches) d.push_back(numerator(r, b) - e.mean * denominator(r, b));
    double s2 = 0, c1 = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        s2 += d[i] * d[i];
        if (i > 0) c1 += d[i] * d[i - 1];
    }
    const double mean_b = sb / k;
    e.se = k > 1 ? std::sqrt(s2 / (k - 1) / k) / mean_b : NAN;
    e.lag1 = s2 > 0 ? c1 / s2 : 0.0;
    return e;
}

// A statistic as reported from k batches: the ratio, or its square root for an RMS, with the
// 95 % half-width (NaN from one batch). The root's interval is by the delta method,
// d sqrt(x) = dx / (2 sqrt x), so an RMS is known to half the relative width of its mean square.
Estimate reported(const Ratio& q, const RatioEstimate& e, std::size_t k) {
    const double half = k > 1 ? student_t975(static_cast<double>(k) - 1) * e.se : NAN;
    if (!q.root) return {e.mean, half};
    const double root = std::sqrt(e.mean);
    return {root, root > 0 ? half / (2 * root) : 0.0};
}

// Accumulates the batches from the accepted steps (StepIntegral between samples: the adaptive
// scheme puts a sample on every contact entry and exit and every other change of force law).
// A step belongs to the batch it ends in, an impact to the batch it starts in.
class BatchObserver {
public:
    std::vector<Batch> batches;
    std::vector<double> peaks;  // every impact's, in time order

    void begin_batch() { batches.emplace_back(); }

    // One accepted step of length dt (0 for the first sample) ending at time t, node position u.
    void observe(double t, double dt, const Eigen::Vector2d& u, const SupportEval& s) {
        const bool contact = in_contact(s);
        const double Fc = contact_force_N(s), slip = contact ? s.v_slip : 0.0;
        Batch& b = batches.back();
        if (!have_prev_ || dt > 0) {  // a repeated sample adds nothing; the first, its start
            const bool same_law = have_prev_ && force_law(s) == prev_law_;
            b.y2 += y2_.add(t, u[0] * u[0], same_law);
            b.z2 += z2_.add(t, u[1] * u[1], same_law);
            b.impulse += impulse_.add(t, Fc, same_law);
            b.wear += wear_.add(t, wear_power_W(s), same_law);
            b.slip2 += slip2_.add(t, slip * slip, same_law);
            if (have_prev_) {
                b.time += dt;
                b.contact_time += contact_time_s(prev_contact_, contact, dt);
            }
        }
        if (contact && !prev_contact_) {
            open_ = batches.size() - 1;
            peak_ = 0;
            batches[open_].impacts += 1;
        }
        if (contact) peak_ = std::max(peak_, Fc);
        if (!contact && prev_contact_) close_impact();
        prev_law_ = force_law(s);
        prev_contact_ = contact;
        have_prev_ = true;
    }
    // A contact still open when the run stops counts with its peak so far (unless its batch was
    // a failed run's partial batch, dropped).
    void finish() {
        if (prev_contact_ && open_ < batches.size()) close_impact();
    }

private:
    void close_impact() {
        Batch& b = batches[open_];
        b.peak += peak_;
        b.peak2 += peak_ * peak_;
        b.largest = std::max(b.largest, peak_);
        peaks.push_back(peak_);
    }
    StepIntegral y2_, z2_, impulse_, wear_, slip2_;
    ForceLaw prev_law_;
    bool have_prev_ = false, prev_contact_ = false;
    std::size_t open_ = 0;
    double peak_ = 0;
};

// The worst relative half-width of the targets over the supports from batches merged `merge`
// at a time, and whether any target's batch means are still correlated. A target that has
// stayed zero at every support (no impact yet) is not known to be zero: rare impacts would be
// missed, so it never passes (the run goes to max_duration_s); a support that has seen none
// while another has is left out of that target's worst.
double worst_rel_ci95(const std::vector<BatchObserver>& supports, std::size_t merge,
                      const std::vector<std::string>& targets, bool& correlated) {
    correlated = false;
    std::vector<std::vector<Batch>> merged_batches;
    for (const BatchObserver& s : supports) merged_batches.push_back(merged(s.batches, merge));
    double w = 0;
    for (const Ratio& q : ratios()) {
        if (std::find(targets.begin(), targets.end(), q.s.name) == targets.end()) continue;
        double worst = 0;
        bool seen = false;
        for (const std::vector<Batch>& b : merged_batches) {
            const RatioEstimate e = estimate(q, b);
            correlated = correlated || e.lag1 > 2.0 / std::sqrt(static_cast<double>(b.size()));
            const Estimate r = reported(q, e, b.size());
            if (!(r.mean != 0)) continue;
            seen = true;
            const double rel = r.ci95 / std::abs(r.mean);
            worst = std::max(worst, std::isfinite(rel) ? rel : INFINITY);
        }
        w = std::max(w, seen ? worst : INFINITY);
    }
    return w;
}

RandomStatistics statistics(const std::vector<Batch>& base, std::size_t merge) {
    RandomStatistics out;
    const std::vector<Batch> b = merged(base, merge);
    for (const Ratio& q : ratios()) {
        out.*q.s.field = reported(q, estimate(q, b), b.size());
    }
    return out;
}

// One integration call's counts, added to the run's.
void count(RandomResponse& out, const IntegrateResult& r) {
    out.steps += r.steps;
    out.evaluations += r.evaluations;
    out.rejected += r.rejected;
    out.events += r.events;
}

RandomResponse run_batches(TubeSimulation& sim, std::size_t supports, const RandomResponseOptions& o) {
    RandomResponse out;
    IntegrateResult r = sim.advance_to(o.transient_s, [](const TubeSample&) {});
    count(out, r);
    out.status = r.status;
    std::vector<BatchObserver> obs(supports);
    std::vector<ResponseSpectrumObserver> spectra;
    if (o.spectrum) spectra.assign(supports, ResponseSpectrumObserver(*o.spectrum));
    const double start_s = sim.t();
    const TubeObserver observe = [&](const TubeSample& sm) {
        HXTUBE_INVARIANT(sm.supports.size() == obs.size(), "a sample of every support the model lists");
        for (std::size_t k = 0; k < obs.size(); ++k) obs[k].observe(sm.t, sm.dt, sm.supports[k].x, *sm.supports[k].ev);
        for (std::size_t k = 0; k < spectra.size(); ++k) spectra[k].observe(sm.t, sm.supports[k].x, sm.supports[k].v);
    };
    while (out.status == StepStatus::ok && sim.t() + o.batch_s <= o.max_duration_s * (1 + 1e-12)) {
        for (BatchObserver& x : obs) x.begin_batch();
        r = sim.advance_to(sim.t() + o.batch_s, observe);
        count(out, r);
        out.status = r.status;
        if (r.status != StepStatus::ok) {
            for (BatchObserver& x : obs) x.batches.pop_back();  // a partial batch is not one
        } else if (static_cast<int>(obs.front().batches.size()) >= o.min_batches) {
            // The convergence test: the targets' intervals from batches merged until uncorrelated.
            const std::size_t k = obs.front().batches.size();
            std::size_t m = 1;
            bool correlated = false;
            double w = worst_rel_ci95(obs, m, o.targets, correlated);
            while (correlated && k / (2 * m) >= static_cast<std::size_t>(o.min_batches)) {
                m *= 2;
                w = worst_rel_ci95(obs, m, o.targets, correlated);
            }
            out.batch_merge = static_cast<std::int64_t>(m);
            out.worst_rel_ci95 = w;
            if (!correlated && w <= o.target_rel_ci95) out.converged = true;
        }
        if (out.converged) break;
    }
    for (BatchObserver& x : obs) x.finish();
    out.simulated_s = sim.t();
    out.batches_s = sim.t() - start_s;
    for (BatchObserver& x : obs) out.impact_peaks_N.push_back(std::move(x.peaks));
    for (const ResponseSpectrumObserver& s : spectra) out.spectra.push_back(s.result());
    out.batches = static_cast<std::int64_t>(obs.front().batches.size());
    // Every statistic at the batch size the test settled on.
    for (const BatchObserver& x : obs) out.supports.push_back(statistics(x.batches, static_cast<std::size_t>(out.batch_merge)));
    out.stats = out.supports.front();
    return out;
}

}  // namespace

const std::vector<RandomStatistic>& random_statistics() {
    static const std::vector<RandomStatistic> all = [] {
        std::vector<RandomStatistic> v;
        for (const Ratio& r : ratios()) v.push_back(r.s);
        return v;
    }();
    return all;
}

const std::vector<std::string>& random_statistic_names() {
    static const std::vector<std::string> n = [] {
        std::vector<std::string> v;
        for (const RandomStatistic& s : random_statistics()) v.emplace_back(s.name);
        return v;
    }();
    return n;
}

double student_t975(double dof) {
    HXTUBE_INVARIANT(dof >= 1, "Student's t needs a degree of freedom");
    // Exact to 1e-9 up to 10 degrees of freedom; beyond, the Cornish-Fisher expansion about the
    // normal quantile (Abramowitz & Stegun 26.7.5), within 5e-6 from 11.
    static constexpr double kTable[] = {12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836,
                                        2.446911851, 2.364624252, 2.306004135, 2.262157163, 2.228138852};
    const auto k = static_cast<std::size_t>(std::lround(dof));  // a batch count less one
    if (k <= 10) return kTable[k - 1];
    const double z = 1.959963984540054, z2 = z * z;
    const double g1 = (z2 + 1) * z / 4;
    const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
    const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
    const double g4 = ((((79 * z2 + 776) * z2 + 1482) * z2 - 1920) * z2 - 945) * z / 92160;
    const double v = dof;
    return z + g1 / v + g2 / (v * v) + g3 / (v * v * v) + g4 / (v * v * v * v);
}

RandomResponse random_response(const RunSpec& spec, const RandomResponseOptions& o) {
    RunSpec s = spec;
    s.integration.duration_s = o.max_duration_s;  // the forces' realisation covers the whole run
    s.keep_history = false;
    const std::unique_ptr<TubeSimulation> sim = s.tube->simulate(s);
    return run_batches(*sim, s.tube->supports(s).size(), o);
}

}  // namespace hxtube
