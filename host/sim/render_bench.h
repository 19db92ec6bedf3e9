// Time per frame of the simulated head camera, for `slamm bench`: the default pose of a scene
// (objects as parsed, neutral arms) rendered `frames` times at the scene's camera size.
#pragma once

#include "engine/context.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm {

struct SimRenderTiming {
  int width = 0, height = 0, frames = 0;
  // Medians over the frames, which resist other processes sharing the CPU with lavapipe.
  double render_ms = 0;  // GPU time of the ray tracing pass
  double noise_ms = 0;   // GPU time of the depth noise pass
  double frame_ms = 0;   // host wall time: prepare, record, submit, wait (no read-back)
};

// frames >= 1; one untimed frame runs first (pipeline warm-up).
SimRenderTiming bench_sim_render(engine::Context& context, const sim::Scene& scene,
                                 const robot::RobotModel& robot, int frames);

}  // namespace slamm
