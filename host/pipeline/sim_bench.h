// The `sim` frame-rate figure for `slamm bench`: the explore script of a scene run for a few
// frames in memory (render + read-back of the head camera, 50 ms of physics with the head
// panning) - what `slamm sim` spends per frame, less the PNG writing.
#pragma once

#include "engine/context.h"
#include "robot/sim/scene.h"

namespace slamm {

struct SimExploreTiming {
  int frames = 0;
  double fps = 0;         // frames per second of wall time (render + physics)
  double render_ms = 0;   // mean per frame: render, wait and read-back
  double physics_ms = 0;  // mean per frame: driving the script and 50 ms of physics
};

// frames >= 1; one untimed frame runs first (pipeline warm-up).
SimExploreTiming bench_sim_explore(engine::Context& context, const sim::Scene& scene, int frames);

}  // namespace slamm
