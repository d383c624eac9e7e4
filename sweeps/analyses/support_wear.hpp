// Archard wear as the analyses report it (transient, random_response): the `wear` options block
// and the life a support's wear work rate gives (physics/archard_wear.hpp), in declared columns.
#pragma once

#include <vector>

#include "column.hpp"
#include "config_reader.hpp"
#include "hxtube/physics/archard_wear.hpp"
#include "hxtube/physics/support.hpp"

namespace hxtube {

// The analysis' "wear" object (coefficient_per_Pa, wall_thickness_m, wall_loss_fraction).
ArchardWearParams read_wear(ConfigNode& analysis);

// The life at a support: its tube's radius and its land's width (the flat scar of docs/WEAR.md).
WearLife support_wear(const ArchardWearParams& p, double wear_work_rate_W, const SupportParams& s);

// wear_volume_rate_m3_per_s, wear_depth_rate_m_per_s, years_to_wall_loss.
const std::vector<ColumnOf<WearLife>>& wear_life_columns();

// The same columns read from a result R through `life`.
template <class R, class Life>
std::vector<ColumnOf<R>> wear_life_columns_of(Life life) {
    std::vector<ColumnOf<R>> out;
    for (const ColumnOf<WearLife>& c : wear_life_columns())
        out.push_back({c.column, [read = c.read, life](const R& r) { return read(life(r)); }});
    return out;
}

}  // namespace hxtube
