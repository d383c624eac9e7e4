#include "analyses/support_wear.hpp"

namespace hxtube {

ArchardWearParams read_wear(ConfigNode& analysis) {
    ArchardWearParams p;
    ConfigNode w = analysis.object("wear");
    p.coefficient_per_Pa = w.number("coefficient_per_Pa", "1/Pa", p.coefficient_per_Pa, non_negative());
    p.wall_thickness_m = w.number("wall_thickness_m", "m", p.wall_thickness_m, positive());
    p.wall_loss_fraction = w.number("wall_loss_fraction", "1", p.wall_loss_fraction, {0.0, 1.0, true, false});
    w.finish();
    return p;
}

WearLife support_wear(const ArchardWearParams& p, double wear_work_rate_W, const SupportParams& s) {
    return archard_wear(p, wear_work_rate_W, s.R() - s.clearance_m, s.L());
}

const std::vector<ColumnOf<WearLife>>& wear_life_columns() {
    using L = WearLife;
    static const std::vector<ColumnOf<L>> c{
        float_column<L>("wear_volume_rate_m3_per_s", "m3/s", "Archard: wear.coefficient_per_Pa x wear_work_rate_W",
                        [](const L& x) { return x.volume_rate_m3_per_s; }),
        float_column<L>("wear_depth_rate_m_per_s", "m/s",
                        "mean depth rate of a flat scar across the support's land until the wall-loss limit "
                        "(docs/WEAR.md)",
                        [](const L& x) { return x.depth_rate_m_per_s; }),
        float_column<L>("years_to_wall_loss", "year",
                        "years until the scar is wear.wall_loss_fraction of the wall deep; null without wear",
                        [](const L& x) { return x.years_to_wall_loss; }),
    };
    return c;
}

}  // namespace hxtube
