#include "hxtube/analyses/model_ratio.hpp"

#include <algorithm>
#include <cmath>

#include "hxtube/physics/squeeze_film.hpp"
#include "hxtube/time/integrator.hpp"

namespace hxtube {

bool is_diametral(const RunSpec& spec) {
    if (spec.initial[0] != 0.0 || spec.initial[2] != 0.0) return false;
    return std::none_of(spec.loads.begin(), spec.loads.end(), [](const auto& l) { return l->acts_in(0); });
}

ModelRatio model_ratio(const RunSpec& spec, const ModelRatioOptions& o) {
    const Tube2Dof sys = make_tube_2dof(spec);
    const SupportParams& s = spec.support;
    const FilmGeometry g{s.R(), s.clearance_m, s.L()};
    const bool inertia = spec.film.inertia;
    std::vector<ModelRatioSample> all;
    auto observe = [&](const auto& sm) {
        const SupportEval& ev = sm.ev.support;
        if (sm.t < o.window_start_s || ev.zone != Zone::fluid) return;
        // Along z the normal is sign(z) ez.
        const double side = sm.x[1] >= 0 ? 1.0 : -1.0;
        const double ee = ev.e - ev.Xw, ve = ev.vn - ev.Xw_dot, an = side * sm.ev.dxdt[3];
        all.push_back({sm.t, short_film(g, spec.fluid, ee, ve, 0.0, inertia, spec.film.convective_inertia).normal(an),
                       finite_film_1d(g, spec.fluid, ee, ve, inertia).normal(an), sm.dt});
    };
    ModelRatio out;
    const IntegrateResult r = integrate_run(sys, spec.initial, spec.integration, observe);
    out.status = r.status;
    out.steps = r.steps;
    double peak = 0;
    for (const ModelRatioSample& x : all) peak = std::max(peak, std::abs(x.finite_N));
    // Time means (each sample weighted by its step), so that an adaptive run's short steps near
    // the wall do not weigh more.
    double sum = 0, time = 0, num = 0, den = 0;
    for (const ModelRatioSample& x : all) {
        if (peak == 0 || std::abs(x.finite_N) < o.threshold_fraction * peak) continue;
        sum += x.dt_s * x.short_N / x.finite_N;
        time += x.dt_s;
        num += x.dt_s * std::abs(x.short_N);
        den += x.dt_s * std::abs(x.finite_N);
        ++out.samples;
    }
    if (time > 0) {
        out.mean = sum / time;
        out.force_weighted = num / den;
    }
    if (o.history_every > 0)
        for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(o.history_every)) out.history.push_back(all[i]);
    return out;
}

}  // namespace hxtube
