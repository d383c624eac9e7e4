// The cost of random responses (`hxtube bench random`, issue 36's yardstick): simulated seconds
// per CPU second of one point of configs/turbulence_wear.json (2-DOF) and of
// configs/multispan_turbulence.json (fe, three supports) at their shipped settings, each with the
// wear work rate's error against a converged run of the same realisation (dopri5_events at a
// tolerance a hundred times tighter), and the built-in Fig. 7 sweep's wall time on every thread.
#pragma once

#include <nlohmann/json.hpp>

namespace hxtube {

// `quick`: shorter runs and a reference ten times tighter only (a smoke run).
// {"cases": [{case, simulated_s, cpu_s, simulated_s_per_cpu_s, steps, us_per_step, wear_work_rate_W,
//             reference_W, relative_error}], "fig7": {points, threads, wall_s}}
nlohmann::json random_benchmark(bool quick);

}  // namespace hxtube
