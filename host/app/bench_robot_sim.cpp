#include "host/app/bench_robot_sim.h"

#include <fmt/format.h>

#include "host/pipeline/sim_bench.h"
#include "host/sim/render_bench.h"
#include "robot/kinematics/ik_bench.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene_parser.h"

namespace slamm::app {

void bench_robot_and_sim(engine::Context& context, int render_frames, nlohmann::json& report) {
  const robot::RobotModel baxter = robot::baxter_model();
  for (const auto side : {robot::Side::left, robot::Side::right}) {
    const char* name = side == robot::Side::left ? "ik_left" : "ik_right";
    const robot::IkBenchStats ik = robot::bench_ik(baxter.arm(side), 1000, 1);
    fmt::print("{:<20} {:>10.1f} us median, {:.1f} mean, {:.1f} p95; {} of {} solved, {} outside limits\n", name,
               ik.median_us, ik.mean_us, ik.p95_us, ik.solved, ik.poses, ik.outside_limits);
    report["robot"][name] = {{"median_us", ik.median_us}, {"mean_us", ik.mean_us}, {"p95_us", ik.p95_us},
                             {"max_us", ik.max_us},       {"poses", ik.poses},     {"solved", ik.solved},
                             {"outside_limits", ik.outside_limits}};
  }
  const SimRenderTiming r = bench_sim_render(context, sim::default_scene(), baxter, render_frames);
  fmt::print("{:<20} {:>10.3f} ms render, {:.3f} ms noise, {:.3f} ms per frame (host), {}x{}, {} frames\n",
             "sim_camera", r.render_ms, r.noise_ms, r.frame_ms, r.width, r.height, r.frames);
  report["sim_camera"] = {{"render_ms", r.render_ms}, {"noise_ms", r.noise_ms}, {"frame_ms", r.frame_ms},
                          {"width", r.width},         {"height", r.height},     {"frames", r.frames}};
  const SimExploreTiming e = bench_sim_explore(context, sim::default_scene(), render_frames);
  fmt::print("{:<20} {:>10.2f} fps ({:.1f} ms render + read-back, {:.1f} ms physics per frame), {} frames\n",
             "sim_explore", e.fps, e.render_ms, e.physics_ms, e.frames);
  report["sim_explore"] = {{"fps", e.fps}, {"render_ms", e.render_ms}, {"physics_ms", e.physics_ms},
                           {"frames", e.frames}};
}

}  // namespace slamm::app
