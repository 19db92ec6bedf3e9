#include "host/sim/render_bench.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "engine/stream.h"
#include "host/sim/scene_renderer.h"

namespace slamm {

SimRenderTiming bench_sim_render(engine::Context& context, const sim::Scene& scene,
                                 const robot::RobotModel& robot, int frames) {
  if (frames < 1) throw std::invalid_argument("bench_sim_render: frames must be at least 1");
  SceneRenderer renderer(context, scene, robot);
  SimState state = initial_sim_state(scene);
  engine::Stream stream(context);
  const auto one_frame = [&] {
    renderer.prepare(state);
    stream.begin();
    renderer.record(stream);
    stream.submit_and_wait();
    ++state.frame_index;
  };
  one_frame();
  std::vector<double> render, noise, wall;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    one_frame();
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    for (const auto& scope : stream.timings()) {
      if (scope.name == "sim render") render.push_back(scope.ms);
      if (scope.name == "sim noise") noise.push_back(scope.ms);
    }
  }
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;  // a queue without timestamps
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  SimRenderTiming t;
  t.width = renderer.intrinsics().width;
  t.height = renderer.intrinsics().height;
  t.frames = frames;
  t.render_ms = median(render);
  t.noise_ms = median(noise);
  t.frame_ms = median(wall);
  return t;
}

}  // namespace slamm
