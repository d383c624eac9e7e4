// Archard's law in its work-rate form: the volume a support wears off a tube per unit time is
// a wear coefficient times the wear work rate, V' = K W' (Pettigrew & Taylor 2003; Frick et al.
// 1984), and the depth that volume makes in a documented scar geometry (docs/WEAR.md).
#pragma once

namespace hxtube {

struct ArchardWearParams {
    // m^3 per J = 1/Pa. Of order 1e-14 for steam-generator tube alloys against support steels
    // (docs/WEAR.md gives the measured range and its spread).
    double coefficient_per_Pa = 20e-15;
    double wall_thickness_m = 1.02e-3;  // the Case 3 tube's (15.88 x 1.02 mm)
    double wall_loss_fraction = 0.4;    // the usual plugging limit: 40 % through-wall
};

// The volume of a flat scar of depth d worn across a cylinder of radius R over a land of width
// w: w times the circular segment of height d. A drilled hole's scar follows the hole's
// curvature and is wider; the flat scar is the deeper, conservative limit for every support type.
double flat_scar_volume_m3(double tube_radius_m, double land_width_m, double depth_m);

struct WearLife {
    double volume_rate_m3_per_s = 0;
    double depth_rate_m_per_s = 0;   // the mean over the life: the limit depth over the time to it
    double years_to_wall_loss = 0;   // the time to wall_loss_fraction of the wall (365.25-day years)
};

WearLife archard_wear(const ArchardWearParams& p, double wear_work_rate_W, double tube_radius_m, double land_width_m);

}  // namespace hxtube
