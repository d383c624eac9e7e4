// Observer: the wear-relevant summary of one support's force history (peak forces, contacts,
// sliding reversals, wear work rate, per-impact statistics) over a metrics window.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "hxtube/observers/contact_measures.hpp"
#include "hxtube/physics/support.hpp"

namespace hxtube {

struct ImpactRecord {
    double start_s = 0, duration_s = 0;
    double peak_force_N = 0;       // peak compressive normal force
    double impulse_N_s = 0;        // integral of the compressive normal force
    double impact_velocity_m_per_s = 0;  // normal velocity at onset
};

struct ImpactMetrics {
    double max_normal_force_N = 0;      // peak compressive normal force (squeeze or contact)
    double max_tangential_force_N = 0;  // peak |Ft|
    double max_penetration_m = 0;       // largest solid deflection Xw in contact
    // Largest film deflection |Xw| at a step that passed the hole's centre off it (turning the
    // normal past 90 degrees while missing the centre): there the wall memory's flip and a
    // resolved pass's carried deflection part, and a fixed step's result depends on the step.
    double centre_pass_deflection_m = 0;
    double normal_force_at_roughness_entry_N = std::numeric_limits<double>::quiet_NaN();
    std::int64_t contact_count = 0;
    std::int64_t sliding_reversal_count = 0;
    double contact_time_fraction = 0;
    double wear_work_rate_W = 0;        // time mean of |Fn_contact| |v_slip|
    double mean_impact_force_N = 0, rms_impact_force_N = 0;  // over impact peaks
    // The tube centre's distance e from the hole's centre: its peak, and its RMS over the window.
    double max_displacement_m = 0, rms_displacement_m = 0;
    double clearance_m = 0;  // the support's radial clearance Cr
    double window_s = 0;
    std::vector<ImpactRecord> impacts;
};

struct ImpactMetricsOptions {
    double window_start_s = 0;
    double roughness_entry_radius_m = 0;  // Cr - hs - hr, Fig. 11(a)'s roughness circle
    double reversal_min_eccentricity = 0.5;  // reversals count only this near the wall (e/Cr)
    double reversal_velocity_band_m_per_s = 1e-4;  // |vt| must leave this band on both sides
    double clearance_m = 0;
};

// A sampled signal's running maximum and time integral, refined where samples lie inside one
// force law (no change of Support::mode, zone or sticking between them): the integral over the
// last step by the parabola through three samples in place of the trapezoid (O(h^3) instead of
// O(h^2)), and a sampled local maximum by the cubic through the four samples around it (O(h^4);
// the parabola's O(h^3) where four do not lie in the law). Both matter for the adaptive
// schemes, whose long steps leave few samples on a peak (docs/CONTACT.md, "Between the samples").
class SampledSignal {
public:
    // `same_law`: the force law has not changed since the previous sample.
    void add(double t, double f, bool same_law);
    void reset() { *this = SampledSignal{}; }
    // A peak awaiting its centred cubic counts by its provisional refinement (the off-centre
    // cubic or the parabola); the centred one may lower it.
    double max() const { return std::max(max_, pending_); }
    double integral() const { return integral_; }

private:
    double t_[3] = {0, 0, 0}, f_[3] = {0, 0, 0};  // the last three samples, newest first
    int count_ = 0, smooth_ = 0;  // samples so far (capped at 2); steps in the current law (at 3)
    double max_ = -std::numeric_limits<double>::infinity(), integral_ = 0;
    double pending_ = -std::numeric_limits<double>::infinity();  // that provisional refinement
};

class ImpactMetricsObserver {
public:
    explicit ImpactMetricsObserver(const ImpactMetricsOptions& o) : o_(o) { m_.impacts.reserve(64); }

    // Fed every accepted state: t, the step dt that led to it, and the support evaluation.
    void observe(double t, double dt, const SupportEval& s);

    template <class SampleT>
    void operator()(const SampleT& sm) { observe(sm.t, sm.dt, sm.ev.support); }

    ImpactMetrics result() const;

private:
    ImpactMetricsOptions o_;
    ImpactMetrics m_;
    bool have_prev_ = false;
    double prev_e_ = 0, prev_Fn_ = 0, prev_Ft_ = 0, prev_Xw_film_ = 0;
    Eigen::Vector2d prev_n_ = Eigen::Vector2d::Zero();
    bool prev_contact_ = false;
    ForceLaw prev_law_;
    SampledSignal normal_, tangential_, impact_, wear_, displacement_, displacement_squared_;
    int last_sign_ = 0;
    double contact_time_ = 0, t_first_ = NAN, t_last_ = NAN;
};

}  // namespace hxtube
