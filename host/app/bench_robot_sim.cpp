#include "host/app/bench_robot_sim.h"

#include <fmt/format.h>

#include <chrono>

#include "host/discovery/fh_segmentation.h"
#include "host/discovery/spectral_superpixels.h"
#include "host/pipeline/discovery_input.h"
#include "host/pipeline/sim_bench.h"
#include "host/sim/render_world.h"
#include "host/sim/scene_renderer.h"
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

void bench_discovery(engine::Context& context, int frames, nlohmann::json& report) {
  const robot::RobotModel baxter = robot::baxter_model();
  const sim::Scene scene = sim::default_scene();
  SceneRenderer renderer(context, scene, baxter, {.draw_robot = false});
  discovery::DiscoveryVideo video;
  SimState state = initial_sim_state(scene);
  for (int t = 0; t < frames; ++t) {
    state.robot.head_pan = -0.3 + 0.6 * t / std::max(1, frames - 1);  // a pan over the table
    state.frame_index = static_cast<std::uint32_t>(t);
    const SimFrame f = renderer.render(state);
    video.K = f.intrinsics;
    video.frames.push_back(discovery_frame(f, f.T_world_camera));
  }
  using Clock = std::chrono::steady_clock;
  discovery::SpectralTimings st;
  auto start = Clock::now();
  (void)discovery::spectral_segments(video, {}, {}, &st);
  const double spectral_s = std::chrono::duration<double>(Clock::now() - start).count();
  start = Clock::now();
  for (const auto& f : video.frames) {
    discovery::DiscoveryVideo one{video.K, {f}};
    (void)discovery::segment_fh(one);
  }
  const double fh_frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count() / frames;
  fmt::print("{:<20} {:>10.2f} s for {} frames {}x{} (flow {:.2f}, affinities {:.2f}, eigen {:.2f}, k-means {:.2f}, "
             "labelling {:.2f}, merge {:.2f}); fh {:.1f} ms per frame; spectral per frame / fh {:.1f}\n",
             "discovery", spectral_s, frames, video.K.width, video.K.height, st.flow, st.affinities, st.eigen,
             st.kmeans, st.labelling, st.merge, fh_frame_ms, spectral_s * 1000 / frames / fh_frame_ms);
  report["discovery"] = {{"frames", frames},
                         {"width", video.K.width},
                         {"height", video.K.height},
                         {"spectral_s", spectral_s},
                         {"spectral_stages_s",
                          {{"flow", st.flow},
                           {"affinities", st.affinities},
                           {"eigen", st.eigen},
                           {"kmeans", st.kmeans},
                           {"labelling", st.labelling},
                           {"merge", st.merge}}},
                         {"fh_ms_per_frame", fh_frame_ms},
                         {"spectral_over_fh_video", spectral_s * 1000 / (fh_frame_ms * frames)},
                         };
}

}  // namespace slamm::app
