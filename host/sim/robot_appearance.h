// How the simulated camera colours Baxter's links. The robot description carries no colours
// (collision shapes only), so they are chosen here after the real robot: red arm segments,
// charcoal joints, torso and pedestal, a black head, gray gripper fingers.
#pragma once

#include <string_view>

#include "robot/sim/scene.h"

namespace slamm {

sim::Appearance robot_link_appearance(std::string_view link_name);

}  // namespace slamm
