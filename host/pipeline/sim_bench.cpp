#include "host/pipeline/sim_bench.h"

#include <chrono>
#include <stdexcept>

#include "host/pipeline/sim_job.h"

namespace slamm {

SimExploreTiming bench_sim_explore(engine::Context& context, const sim::Scene& scene, int frames) {
  if (frames < 1) throw std::invalid_argument("bench_sim_explore: frames must be at least 1");
  // Each step renders the frame after its own (SimSession::step): with frames + 2, the timed
  // steps render `frames` frames.
  SimSession session(context, scene, SimScript{}, frames + 2);
  const auto ignore = [](const SimRecord&) {};
  session.step(ignore);  // warm-up
  const double render0 = session.render_ms(), physics0 = session.physics_ms();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) session.step(ignore);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SimExploreTiming t;
  t.frames = frames;
  t.fps = frames / wall;
  t.render_ms = (session.render_ms() - render0) / frames;
  t.physics_ms = (session.physics_ms() - physics0) / frames;
  return t;
}

}  // namespace slamm
