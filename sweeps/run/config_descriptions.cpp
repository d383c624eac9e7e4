#include "run/config_descriptions.hpp"

#include <algorithm>
#include <utility>

namespace hxtube {

const std::vector<KeyMeaning>& run_key_meanings() {
    static const std::vector<KeyMeaning> m{
        {"/description", "free text, kept in the output files"},
        // The tube.
        {"/tube/model", "\"2dof\": the paper's test-code tube, eq. (19); \"6dof\": eq. (21); \"fe\": the finite-element beam with modal superposition (docs/FE_TUBE.md)"},
        {"/tube/mass_kg", "2-DOF tube: modal mass in Y and Z"},
        {"/tube/stiffness_N_per_m", "2-DOF tube: modal stiffness (85 Hz with 0.24 kg)"},
        {"/tube/damping_N_s_per_m", "2-DOF tube: structural damping (the paper neglects it)"},
        {"/tube/span_m", "6-DOF tube: the simply supported span its DOF come from (0.6 m gives 83.6 Hz laterally with the default section)"},
        {"/tube/damping_ratio", "6-DOF tube: every DOF's damping, c = 2 zeta sqrt(k m)"},
        {"/tube/dofs/*/mass_kg", "6-DOF tube: this translation's own mass (default: from the span)"},
        {"/tube/dofs/*/stiffness_N_per_m", "6-DOF tube: this translation's own stiffness (default: from the span)"},
        {"/tube/dofs/*/damping_N_s_per_m", "6-DOF tube: this translation's own damping"},
        {"/tube/dofs/*/inertia_kg_m2", "6-DOF tube: this rotation's own inertia (default: from the span)"},
        {"/tube/dofs/*/stiffness_N_m_per_rad", "6-DOF tube: this rotation's own stiffness (default: from the span)"},
        {"/tube/dofs/*/damping_N_m_s_per_rad", "6-DOF tube: this rotation's own damping"},
        {"/tube/dofs/*/held", "6-DOF tube: keep this DOF at rest (x, rx, ry, rz all held: the 2-DOF tube exactly)"},
        {"/tube/length_m", "fe tube: length along X (none with a centreline)"},
        {"/tube/centreline/*/straight_m", "fe tube: a straight run of this length (or an arc: arc_radius_m with arc_deg)"},
        {"/tube/centreline/*/arc_radius_m", "fe tube: an arc of this radius in the x-y plane"},
        {"/tube/centreline/*/arc_deg", "fe tube: the arc's angle (docs/FE_TUBE.md, \"Centreline\")"},
        {"/tube/heading_deg", "fe tube: the centreline's start direction in the x-y plane"},
        {"/tube/closed", "fe tube: the centreline closes on itself (a ring)"},
        {"/tube/elements", "fe tube: equal beam elements; nodes are 0..elements"},
        {"/tube/modes", "fe tube: modes kept in the superposition"},
        {"/tube/modal_damping", "fe tube: damping ratio of every mode"},
        {"/tube/shear_deformation", "fe tube: Timoshenko's shear deformation (false, with rotary_inertia false: Euler-Bernoulli)"},
        {"/tube/rotary_inertia", "fe tube: the sections' rotary inertia"},
        {"/tube/section/outer_diameter_m", "outer diameter D"},
        {"/tube/section/wall_thickness_m", "wall thickness, up to D/2"},
        {"/tube/section/E_Pa", "Young's modulus"},
        {"/tube/section/poisson", "Poisson's ratio nu (G = E / (2 (1 + nu)))"},
        {"/tube/section/density_kg_per_m3", "density of the wall"},
        {"/tube/section/internal_fluid_density_kg_per_m3", "density of the fluid inside, which moves with the tube"},
        {"/tube/section/external_fluid_density_kg_per_m3", "density of the fluid outside (the hydrodynamic mass)"},
        {"/tube/section/added_mass_coefficient", "C_m of the hydrodynamic mass (about 1 alone, a few in a confined bundle)"},
        {"/tube/section/added_mass_confinement/array", "instead of added_mass_coefficient, the confinement correlation's for this array (docs/FLUIDELASTIC.md)"},
        {"/tube/section/added_mass_confinement/pitch_ratio", "the array's pitch over diameter P/D, for the confinement correlation"},
        {"/tube/section_zones/*/from_m", "fe tube: where this zone of its own section begins, along the tube (arc length)"},
        {"/tube/section_zones/*/to_m", "fe tube: where the zone ends"},
        {"/tube/constraints/*/nodes", "fe tube: the nodes held (\"all\" or a list of node numbers)"},
        {"/tube/constraints/*/dofs", "fe tube: the DOF held there, among x, y, z, rx, ry, rz"},
        {"/tube/constraints/*/stiffness", "fe tube: a spring to ground of this stiffness instead of holding (N/m, N m/rad)"},
        // The supports.
        {"/support/type", "\"circular\": drilled hole with its squeeze film; \"dry_circular\": without film; \"flat_bar\": a pair of flat bars; \"trefoil\", \"quatrefoil\": broached holes of three or four flat lands (all but the first contact only, docs/FE_TUBE.md)"},
        {"/support/bar_normal_deg", "flat bars: their normal; trefoil, quatrefoil: the first land's normal; degrees from Y toward Z"},
        {"/support/hole_diameter_m", "D of the hole, more than twice the clearance (flat bars: tube diameter + 2 Cr; D/2 - Cr is the tube radius)"},
        {"/support/clearance_m", "radial clearance Cr, below D/2"},
        {"/support/length_over_diameter", "L/D of the support"},
        {"/support/inclination_deg", "alpha, the tube's tilt in the support; hs = (L/2) tan(alpha), eq. (10)"},
        {"/support/roughness_m", "hr, the summed r.m.s. roughness of tube and support; hr + hs below Cr"},
        {"/support/K_N_per_m", "contact stiffness K (Hunt-Crossley)"},
        {"/support/beta_s_per_m", "Hunt-Crossley damping beta"},
        {"/support/operating_pressure_Pa", "P_oper of eq. (15), the suction limit"},
        {"/support/vapour_pressure_Pa", "P_vap of eq. (15), at most P_oper"},
        {"/support/contact_tangential_film", "the tangential film force in full contact: continuous through it, or the paper's frozen value (docs/CONTACT.md, zones)"},
        {"/support/contact_zone_gap", "which gap chooses the contact zone: the film balance's or the tube's (docs/CONTACT.md, zones)"},
        {"/support/contact_exit", "when a contact ends: the carried film balance holds the wall clear, or the asperities stop pressing (docs/CONTACT.md, zones)"},
        {"/support/friction/mu0", "plateau kinetic friction coefficient, eq. (4)"},
        {"/support/friction/full_angle_deg", "impact angle from which mu_k is mu0 (smaller angles, less)"},
        {"/support/friction/static_over_kinetic", "mu_s / mu_k"},
        {"/support/friction/stick_velocity_m_per_s", "v_c, the sliding speed below which the contact may stick"},
        {"/supports/*/node", "fe tube: the node this loose support holds (required)"},
        // The fluid in the supports and the film.
        {"/fluid/density_kg_per_m3", "rho of the fluid in the supports' clearance"},
        {"/fluid/viscosity_Pa_s", "mu of the fluid in the supports' clearance"},
        {"/film/model", "\"short\": eq. (1); \"short_modified\": eq. (1) times F_mod, eq. (24)"},
        {"/film/inertia", "the film's inertia terms (false: the viscous term only, Fig. 6 dashed)"},
        {"/film/convective_inertia", "eq. (1)'s velocity-squared inertia terms, or the energy-consistent ones (1/1.8 of them; docs/MODEL.md)"},
        {"/film/fmod/b", "F_mod = 1 / (1 + b L/D + c (L/D)^2), eq. (24); hxtube fit-fmod refits it"},
        {"/film/fmod/c", "F_mod's quadratic coefficient, eq. (24)"},
        // The start.
        {"/initial/y_m", "tube centre at t = 0, Y (inside the clearance)"},
        {"/initial/z_m", "tube centre at t = 0, Z (inside the clearance)"},
        {"/initial/vy_m_per_s", "tube velocity at t = 0, Y"},
        {"/initial/vz_m_per_s", "tube velocity at t = 0, Z"},
        {"/initial/wall", "the wall at t = 0: undeformed 1 us before (moving with the tube), or the film balance at zero wall rates (docs/MODEL.md)"},
        // The loads.
        {"/excitation/*/type", "\"harmonic\", or \"random\" (a stationary Gaussian force of a given PSD, docs/RANDOM.md)"},
        {"/excitation/*/direction", "the force's direction: \"y\" or \"z\"; a random one also \"yz\" (two forces of that PSD)"},
        {"/excitation/*/node", "fe tube: the node the force acts at (required there, but for a random force over a span_m)"},
        {"/excitation/*/amplitude_N", "harmonic: the force's amplitude"},
        {"/excitation/*/frequency_Hz", "harmonic: its frequency (0 with phase_rad pi/2: a constant force)"},
        {"/excitation/*/phase_rad", "harmonic: its phase"},
        {"/excitation/*/waveform", "harmonic: sine or cosine"},
        {"/excitation/*/start_s", "harmonic: switched on at"},
        {"/excitation/*/duration_s", "harmonic: switched off after this long"},
        {"/excitation/*/seed", "random: the realisation (each entry, and each sweep point, its own stream of it)"},
        {"/excitation/*/yz_correlation", "random, direction yz: the correlation of the y and z forces at every frequency (coherence its square)"},
        {"/excitation/*/psd/frequency_Hz", "random: the PSD table's frequencies, at least two, positive and increasing"},
        {"/excitation/*/psd/N2_per_Hz", "random: the one-sided force PSD, one per frequency, log-log between points, 0 outside"},
        {"/excitation/*/psd/N2_per_m2_per_Hz", "random, with span_m: the PSD of the force per unit length (one per frequency), instead of N2_per_Hz"},
        {"/excitation/*/psd/scale", "random: multiplies the table (a flow level)"},
        {"/excitation/*/span_m", "random, fe tube: a force per unit length over this span [x0, x1] of the tube, 0 <= x0 < x1 <= its length, holding a node"},
        {"/excitation/*/correlation_length_m", "random, per unit length (required with span_m or cross_flow): the coherence exp(-distance / this)"},
        {"/excitation/*/loaded_length_m", "random, per unit length on a 2-DOF or 6-DOF tube (required with cross_flow there): the rigid length whose resultant acts on it"},
        {"/excitation/*/cross_flow/spectrum", "random, in place of psd: a named cross-flow turbulence spectrum (docs/RANDOM.md, \"Named cross-flow spectra\")"},
        {"/excitation/*/cross_flow/gap_velocity_m_per_s", "the cross flow's gap velocity V"},
        {"/excitation/*/cross_flow/band_Hz", "the band [f_lo, f_hi] the force is synthesised over"},
        {"/excitation/*/cross_flow/phi0", "the spectrum's level Phi0 (models 2 and 3; default 1.5e-3, model 3 5e-3)"},
        {"/excitation/*/cross_flow/beta", "the spectrum's slope exponent (models 2 and 3; default 2.7 in [0, 10], model 3 0.5 in [-10, 10])"},
        {"/excitation/*/cross_flow/reduced_frequency_knee", "the reduced frequency of the knee f_rc (models 2 and 3; default 0.1, model 3 0.2)"},
        {"/excitation/*/cross_flow/phi0_high", "model 3: the level above the knee"},
        {"/excitation/*/cross_flow/beta_high", "model 3: the slope exponent above the knee"},
        // The cross flow (docs/FLUIDELASTIC.md).
        {"/flow/gap_velocity_m_per_s", "U_p, the reference gap (pitch) velocity (or free_stream_velocity_m_per_s with pitch_ratio)"},
        {"/flow/free_stream_velocity_m_per_s", "U, with pitch_ratio: U_p = U P / (P - D)"},
        {"/flow/pitch_ratio", "P/D of the tubes of a row across the flow, with free_stream_velocity_m_per_s"},
        {"/flow/density_kg_per_m3", "the flow's density"},
        {"/flow/void_fraction", "instead of density_kg_per_m3: the homogeneous mixture density alpha rho_g + (1 - alpha) rho_l"},
        {"/flow/liquid_density_kg_per_m3", "rho_l of the two-phase mixture"},
        {"/flow/gas_density_kg_per_m3", "rho_g of the two-phase mixture"},
        {"/flow/acts_in", "the directions the fluidelastic force acts in (\"y\", \"z\", \"yz\")"},
        {"/flow/loaded_length_m", "2-DOF or 6-DOF tube: the length of tube in the flow (its mass per length is its mass over this)"},
        {"/flow/connors_K", "Connors' constant K: one value or a range [low, high]"},
        {"/flow/reduced_velocity_frequency_Hz", "one frequency for every coordinate's reduced velocity (0: each its own)"},
        {"/flow/max_displacement_m", "a response beyond this at a node in the flow ends a run with fluidelastic_runaway (default: the tube's outer diameter)"},
        {"/flow/fluidelastic/model", "the fluidelastic force: \"damping_stiffness\" (coefficients by reduced velocity) or \"time_lag\""},
        {"/flow/fluidelastic/reduced_velocity", "damping_stiffness: the table's reduced velocities U/(f D)"},
        {"/flow/fluidelastic/C_d", "the damping coefficient (damping_stiffness: one per reduced velocity; negative is negative damping)"},
        {"/flow/fluidelastic/C_k", "the stiffness coefficient (damping_stiffness: one per reduced velocity)"},
        {"/flow/fluidelastic/mu", "time_lag: the lag tau = mu D / U"},
        {"/flow/zones/*/from_m", "fe tube: where this zone of the flow begins, along the tube (arc length)"},
        {"/flow/zones/*/to_m", "fe tube: where the zone ends"},
        {"/flow/zones/*/velocity_ratio", "the zone's gap velocity over U_p"},
        // Time integration.
        {"/integration/scheme", "the integration scheme (docs/SCHEMES.md): ark4_imex_events (the default), dopri5_events, or fixed RK4 steps"},
        {"/integration/dt_s", "time step; an adaptive scheme's largest step (default 8e-6 s for the adaptive schemes, 1e-6 s for RK4), below the duration"},
        {"/integration/duration_s", "simulated time"},
        {"/integration/rtol", "adaptive schemes (an error for the others): local error per step, relative to each state component's largest magnitude and, for the wall deflection, to the clearance (toward 1e-10 some runs' step counts grow as 1/rtol, docs/ACCURACY.md)"},
        {"/integration/event_time_tol_s", "adaptive schemes: how closely a switch of the force law is located, at most dt_s"},
        // Metrics and output.
        {"/metrics/window_start_s", "metrics ignore earlier times; within the duration"},
        {"/metrics/reversal_min_eccentricity", "sliding reversals count only at e/Cr above this"},
        {"/output/history", "keep the time history"},
        {"/output/history_every", "keep every n-th step"},
        {"/output/node_histories", "fe tube: record these nodes' six displacements (/nodes/<node>)"},
        {"/output/impact_force_bins", "bins of the impact peak forces' histogram (impact_forces group)"},
        {"/output/spectrum/segment_s", "Welch segment of each support node's displacement PSD (spectrum group; docs/WEAR.md), within the metrics window"},
        {"/output/spectrum/sample_rate_Hz", "the PSD's uniform sample rate (it reaches half of it)"},
    };
    return m;
}

const std::vector<KeyMeaning>& sweep_key_meanings() {
    static const std::vector<KeyMeaning> m{
        {"/description", "free text, kept in the results file"},
        {"/base_config", "a run config file for the base, relative to the sweep file (instead of base)"},
        {"/combine", "how the axes make points: \"grid\" (Cartesian product, the first axis slowest), \"zip\" (equal lengths, in step), \"latin_hypercube\" or \"monte_carlo\" (samples drawn from each axis' distribution)"},
        {"/samples", "latin_hypercube, monte_carlo: the number of points drawn"},
        {"/seed", "latin_hypercube, monte_carlo: the design's seed (the same points on any ranks, threads and platform)"},
        {"/axes/*/path", "the JSON pointer of a run-config key (its parent in the resolved base)"},
        {"/axes/*/name", "the column's name (default: the key's last component)"},
        {"/axes/*/values", "the axis' values (or start, stop, num)"},
        {"/axes/*/start", "the first value, with stop and num"},
        {"/axes/*/stop", "the last value"},
        {"/axes/*/num", "the number of values from start to stop"},
        {"/axes/*/scale", "\"lin\" or \"log\" spacing from start to stop"},
        {"/axes/*/distribution", "sampling: \"uniform\" (low, high), \"log_uniform\" (low > 0, high), \"normal\" (mean, std) or \"lognormal\" (median, sigma_log), in the parameter's unit"},
        {"/axes/*/low", "sampling: the lower bound (uniform, log_uniform; truncates normal and lognormal)"},
        {"/axes/*/high", "sampling: the upper bound (uniform, log_uniform; truncates normal and lognormal)"},
        {"/axes/*/mean", "sampling, normal: the mean"},
        {"/axes/*/std", "sampling, normal: the standard deviation"},
        {"/axes/*/median", "sampling, lognormal: the median"},
        {"/axes/*/sigma_log", "sampling, lognormal: the standard deviation of ln x"},
        {"/tubes/*/name", "the tube's name (the file's tube_names, by tube_index)"},
        {"/tubes/*/set", "the tube's run-config keys: JSON pointer to value; every tube runs over the axes"},
        {"/analyses/transient/error_estimate", "run each point again tighter (RK4: dt/2; dopri5_events: rtol/10; ark4_imex_events: rtol/10 and half the largest step) and store the metrics' error estimates"},
        {"/analyses/transient/wear/coefficient_per_Pa", "Archard's wear coefficient K (an input: it depends on the materials and the water)"},
        {"/analyses/transient/wear/wall_thickness_m", "the tube's wall thickness, for the life"},
        {"/analyses/transient/wear/wall_loss_fraction", "the fraction of the wall whose loss ends the life"},
        {"/analyses/random_response/target_rel_ci95", "stop when every target's 95 % half-width over its mean is below this"},
        {"/analyses/random_response/targets", "the statistics the stopping test is on (default: wear_work_rate_W)"},
        {"/analyses/random_response/transient_s", "simulated time before the batches (the start's transient)"},
        {"/analyses/random_response/batch_s", "each batch's simulated time"},
        {"/analyses/random_response/min_batches", "batches before the first stopping test"},
        {"/analyses/random_response/max_duration_s", "the most simulated time, the transient included"},
        {"/analyses/random_response/impact_force_bins", "bins of the impact peak forces' histogram (/random_impact_forces)"},
        {"/analyses/random_response/spectrum/segment_s", "the Welch segment of each support node's displacement PSD (/random_spectra)"},
        {"/analyses/random_response/spectrum/sample_rate_Hz", "the PSD's uniform sample rate (it reaches half of it)"},
        {"/analyses/random_response/wear/coefficient_per_Pa", "Archard's wear coefficient K (an input: it depends on the materials and the water)"},
        {"/analyses/random_response/wear/wall_thickness_m", "the tube's wall thickness, for the life"},
        {"/analyses/random_response/wear/wall_loss_fraction", "the fraction of the wall whose loss ends the life"},
        {"/analyses/stability/modes", "the bending modes screened for fluidelastic instability"},
        {"/analyses/stability/support_nodes", "the fe tube's loose supports in its modes: \"pinned\" or \"free\""},
        {"/analyses/stability/search_up_to_m_per_s", "the highest gap velocity searched for the critical one (0: the coefficient tables' end)"},
        {"/analyses/model_ratio/window_start_s", "the ratio of the short to the finite-length film force is averaged after this time"},
        {"/analyses/model_ratio/threshold_fraction", "samples count where |finite| is at least this fraction of its peak"},
        {"/analyses/model_ratio/history_every", "keep every n-th sample of both film forces in /model_ratio_history (0: none)"},
        {"/analyses/frequency_response/method", "\"stepped_sine\" or \"shooting\" (periodic orbits continued along the branch)"},
        {"/analyses/frequency_response/excitation_index", "the harmonic excitation entry whose frequency is stepped"},
        {"/analyses/frequency_response/band_Hz", "the band [f_lo, f_hi]"},
        {"/analyses/frequency_response/num", "evenly spaced frequencies over the band"},
        {"/analyses/frequency_response/sweep", "stepped sine: \"up\" or \"down\" the band (each stays on its branch)"},
        {"/analyses/frequency_response/block_cycles", "stepped sine: cycles per block of the steady-state test"},
        {"/analyses/frequency_response/steady_blocks", "stepped sine: steady when the last steady_blocks + 1 blocks' amplitudes agree"},
        {"/analyses/frequency_response/steady_rtol", "stepped sine: how closely those amplitudes agree"},
        {"/analyses/frequency_response/min_cycles", "stepped sine: cycles at least, at each frequency"},
        {"/analyses/frequency_response/max_cycles", "stepped sine: cycles at most, at each frequency"},
        {"/analyses/frequency_response/refine_levels", "stepped sine: bisections of the intervals holding the peak and the half-power crossings"},
        {"/analyses/frequency_response/shooting/newton_tol", "shooting: Newton's tolerance on x(T) - x(0), in typical-scale units"},
        {"/analyses/frequency_response/shooting/max_newton", "shooting: Newton iterations at most, per orbit"},
        {"/analyses/frequency_response/shooting/fd_step", "shooting: the forward differences' step, in typical-scale units"},
        {"/analyses/frequency_response/shooting/max_arclength_step", "shooting: the continuation's largest arclength step"},
        {"/analyses/frequency_response/shooting/max_branch_points", "shooting: branch points at most"},
        {"/analyses/frequency_response/shooting/half_period_symmetry", "shooting: use the half-period map where the support and forcing allow it"},
    };
    return m;
}

bool key_pattern_matches(const std::string& pattern, const std::string& path) {
    std::size_t i = 0, j = 0;
    while (i < pattern.size() && j < path.size()) {
        if (pattern[i] == '*') {
            ++i;
            while (j < path.size() && path[j] != '/') ++j;
        } else if (pattern[i++] != path[j++]) {
            return false;
        }
    }
    return i == pattern.size() && j == path.size();
}

std::string run_key_meaning(const std::string& path) {
    static const std::pair<const char*, const char*> kSameAs[] = {
        {"/supports/*/", "/support/"}, {"/tube/section_zones/*/", "/tube/section/"}, {"/flow/zones/*/", "/flow/"}};
    for (const KeyMeaning& k : run_key_meanings())
        if (key_pattern_matches(k.pattern, path)) return k.meaning;
    for (const auto& [from, to] : kSameAs) {
        const std::string prefix = from;
        const std::size_t star = prefix.find('*');
        // "/supports/*/X" -> "/support/X", for any index.
        if (path.compare(0, star, prefix, 0, star) != 0) continue;
        const std::size_t after = path.find('/', star);
        if (after == std::string::npos) continue;
        const std::string rest = path.substr(after + 1);
        const std::string m = run_key_meaning(to + rest);
        if (!m.empty()) return m;
    }
    return "";
}

std::string sweep_key_meaning(const std::string& path) {
    for (const KeyMeaning& k : sweep_key_meanings())
        if (key_pattern_matches(k.pattern, path)) return k.meaning;
    return "";
}

}  // namespace hxtube
