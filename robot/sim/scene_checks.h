// The geometric rules a parsed scene must obey, checked once so that the simulation never
// starts in a state that is not what the author meant: every object and decal lies within the
// table top, no two objects interpenetrate, names are unique, and Baxter does not stand in the
// table. Throws SceneError naming the offending key path.
#pragma once

#include "robot/sim/scene.h"

namespace slamm::sim {

void check_scene(const Scene& scene);

}  // namespace slamm::sim
