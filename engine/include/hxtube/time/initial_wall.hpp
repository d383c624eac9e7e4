// The wall's state at t = 0, which the paper leaves open (docs/MODEL.md, "the initial wall"):
// undeformed kStartWallAge_s before the start, so that it moves with the tube from the first
// step; or the film balance of the initial state at zero wall rates (the tube has been there a
// while).
#pragma once

namespace hxtube {

enum class InitialWall { undeformed, quasi_static };

}  // namespace hxtube
