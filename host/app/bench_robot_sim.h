// The robot and simulator part of `slamm bench`: IK microseconds per solve (robot/kinematics)
// the simulated head camera's time per frame (host/sim) and the simulator's frame rate on the
// explore script (host/pipeline), printed and added to the report.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/context.h"

namespace slamm::app {

// `render_frames` >= 1 frames of the default scene; 1000 IK targets per arm.
void bench_robot_and_sim(engine::Context& context, int render_frames, nlohmann::json& report);

// Appearance discovery (issue 5): D (spectral) on `frames` frames of the default scene at the
// camera's 640x480, rendered as the explore script pans the head, with its time split into
// stages; Felzenszwalb-Huttenlocher per frame on the same frames; and their ratio.
void bench_discovery(engine::Context& context, int frames, nlohmann::json& report);

}  // namespace slamm::app
