#include "host/pipeline/recorded_run.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <vector>

#include "engine/context.h"
#include "host/core/input_error.h"
#include "host/core/interrupt.h"
#include "host/core/progress_line.h"
#include "host/discovery/overlay.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_read_ahead.h"
#include "host/io/gltf_writer.h"
#include "host/io/image_io.h"
#include "host/io/ply_writer.h"
#include "host/io/trajectory_io.h"
#include "host/mesh/marching_cubes.h"
#include "host/pipeline/discovery_input.h"
#include "host/pipeline/discovery_report.h"
#include "host/pipeline/motion_watch.h"
#include "host/pipeline/run_discovery.h"
#include "host/pipeline/run_figures.h"
#include "host/pipeline/summary_json.h"
#include "host/slam/scene_slam.h"
#include "host/slam/volume_fit.h"
#include "host/verify/candidate_verdicts.h"

namespace slamm {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// As in the simulated run: a table-top scene lies within 2 m of the camera.
constexpr double kSceneDepth = 2.0;

nlohmann::json box_json(const OrientedBox& b) {
  nlohmann::json axes = nlohmann::json::array();
  for (int c = 0; c < 3; ++c) axes.push_back({b.axes(0, c), b.axes(1, c), b.axes(2, c)});
  return {{"centre_world", {b.centre.x(), b.centre.y(), b.centre.z()}},
          {"axes_world", axes},
          {"extents_m", {b.extents.x(), b.extents.y(), b.extents.z()}}};
}

}  // namespace

void run_recorded(const RecordedRunOptions& o) {
  const auto dataset = io::open_dataset(o.dataset, o.format, o.depth_scale, o.topics);
  if (o.explore_frames < 2) throw InputError("--explore-frames", "must be at least 2");
  if (o.discovery_frames < 2 || o.discovery_frames > o.explore_frames) {
    throw InputError("--discovery-frames", fmt::format("must be between 2 and --explore-frames ({})", o.explore_frames));
  }
  const auto n = static_cast<int>(dataset->size());
  if (n < o.explore_frames + 2) {
    throw InputError(o.dataset, fmt::format("has {} frames: --explore-frames {} needs at least {} (the rest are watched)",
                                            n, o.explore_frames, o.explore_frames + 2));
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out / "figures", ec);
  if (ec) throw InputError(o.out, "cannot create the output folder");

  engine::Context context;
  const Intrinsics k = dataset->intrinsics();
  SceneSlamConfig config;
  config.preprocess.depth_scale = static_cast<float>(dataset->depth_scale());
  const io::RgbdFrame first = dataset->load(0);
  const Pose initial = first.ground_truth.value_or(Pose::Identity());
  config.volume = fit_volume(first.depth, k, initial, config.preprocess,
                             {.resolution = o.resolution, .max_depth = kSceneDepth});
  SceneSlam slam(context, k, config, initial);
  // Frame i + 1 is read while the loops below work on frame i.
  io::FrameReadAhead reader(*dataset, 1, static_cast<std::size_t>(n));

  // Explore: E and F on the first frames; K of them for discovery.
  ProgressLine progress;
  progress.note(fmt::format("explore: {} of {} frames of {}", o.explore_frames, n, o.dataset.string()));
  const int stride = o.explore_frames / o.discovery_frames;
  discovery::DiscoveryVideo video;
  video.K = k;
  std::vector<std::string> frame_ids;
  std::vector<io::StampedPose> trajectory;
  std::vector<double> explore_ms, watch_ms, gamma_ms;
  int tracking_failures = 0;
  for (int i = 0; i < o.explore_frames; ++i) {
    stop_if_interrupted(fmt::format("while exploring (frame {})", i));
    const io::RgbdFrame f = i == 0 ? first : reader.next();
    const FrameReport r = slam.process_frame(f.depth, f.rgba);
    if (i > 0 && !r.tracked) ++tracking_failures;
    trajectory.push_back({f.timestamp, r.world_from_camera});
    explore_ms.push_back(r.frame_ms);
    progress.update(fmt::format("[explore] frame {}/{}  {:.0f} ms  {}", i + 1, o.explore_frames, r.frame_ms,
                                tracking_label(r, i == 0)));
    if (i % stride == 0 && static_cast<int>(video.frames.size()) < o.discovery_frames) {
      video.frames.push_back(discovery_frame(f, dataset->depth_scale(), r.world_from_camera));
      frame_ids.push_back(f.id);
    }
  }

  progress.update("[discover] spectral segments of the exploration frames", true);
  const RunDiscovery found = discover_candidates(video);
  progress.note(fmt::format("discover: {} candidates ({} segments) in {:.1f} s", found.candidates.size(), found.segments,
                            found.seconds));
  for (const std::size_t t : {std::size_t{0}, video.frames.size() - 1}) {
    io::write_image_atomic(o.out / "figures" / fmt::format("discovery_{}.png", frame_ids[t]),
                           discovery::draw_overlay(video.frames[t].bgr, found.labels[t], found.candidates, t));
  }

  // Watch: E without F, Gamma, and evidence for every candidate at once (FreshMotion: what
  // already differs from S_0 at the watch's first frame is not new motion).
  CandidateVerdicts verdicts(found.boxes, k);
  MotionWatch watch(context, k);
  std::vector<std::optional<RunFigure>> strongest(found.candidates.size());
  std::vector<double> best_share(found.candidates.size(), -1.0);
  FreshMotion fresh_motion;
  for (int i = o.explore_frames; i < n; ++i) {
    stop_if_interrupted(fmt::format("while watching (frame {})", i));
    const auto t0 = Clock::now();
    const io::RgbdFrame f = reader.next();
    const FrameReport r = slam.process_frame(f.depth, f.rgba, {.fusion = Fusion::off});
    if (!r.tracked) ++tracking_failures;
    trajectory.push_back({f.timestamp, r.world_from_camera});
    const MotionSegmentation motion = watch.observe(slam);
    gamma_ms.push_back(watch.gpu_ms());
    const cv::Mat1b fresh = fresh_motion(motion.mask);
    verdicts.observe(i, fresh, r.world_from_camera);
    cv::Mat3b live;  // converted once, for whichever candidates' figures this frame becomes
    for (std::size_t c = 0; c < found.candidates.size(); ++c) {
      const double share = verdicts.evidence()[c].max_share;
      if (share <= best_share[c]) continue;
      best_share[c] = share;
      if (live.empty()) live = io::bgr_from_rgba(f.rgba);
      strongest[c] = RunFigure{live, fresh.clone(), motion, box_footprint(found.boxes[c], r.world_from_camera, k), i};
    }
    watch_ms.push_back(ms_since(t0));
    int moving = 0;
    for (const CandidateEvidence& e : verdicts.evidence()) moving += e.verified(verdicts.params()) ? 1 : 0;
    progress.update(fmt::format("[watch] frame {}/{}  {:.0f} ms  {}  motion regions {}, candidates moved so far {}/{}",
                                i + 1, n, watch_ms.back(), tracking_label(r, false),
                                motion.regions.size(), moving, found.candidates.size()));
  }

  // Verify and report.
  nlohmann::json objects = nlohmann::json::array(), rejected = nlohmann::json::array(), list = nlohmann::json::array();
  for (std::size_t c = 0; c < found.candidates.size(); ++c) {
    const CandidateEvidence& e = verdicts.evidence()[c];
    const bool verified = e.verified(verdicts.params());
    const std::string name = fmt::format("candidate_{:02d}", found.candidates[c].id);
    list.push_back({{"id", found.candidates[c].id},
                    {"name", name},
                    {"verdict", verified ? "verified" : "rejected"},
                    {"frames_seen", e.frames_seen},
                    {"frames_moving", e.frames_moving},
                    {"first_moving_frame", e.first_moving_frame},
                    {"max_share", e.max_share}});
    if (verified) {
      nlohmann::json j{{"id", static_cast<int>(objects.size())}, {"candidate", found.candidates[c].id},
                       {"verified", true}, {"action", "none (recorded)"}, {"learned", false},
                       {"failure", "models are not learned from recorded runs yet"},
                       {"first_moving_frame", e.first_moving_frame}, {"frames_moving", e.frames_moving}};
      j["box"] = box_json(found.boxes[c]);
      j["extents_m"] = j["box"]["extents_m"];
      objects.push_back(j);
    } else {
      rejected.push_back({{"candidate", found.candidates[c].id}, {"name", name},
                          {"reason", "no motion in its footprint while watched"}});
    }
    if (strongest[c]) {
      io::write_image_atomic(o.out / "figures" / fmt::format("verify_{}.png", name),
                             draw_run_figure(*strongest[c], verified ? "verified" : "rejected"));
    }
  }
  io::write_text_atomic(o.out / "verification.json", nlohmann::json{{"candidates", list}}.dump(1) + "\n");
  nlohmann::json cand{{"frames", frame_ids}, {"support_plane", plane_json(found.plane)}, {"candidates", nlohmann::json::array()}};
  for (const auto& c : found.candidates) cand["candidates"].push_back(candidate_json(c, frame_ids));
  io::write_text_atomic(o.out / "candidates.json", cand.dump(1) + "\n");
  io::write_text_atomic(o.out / "report.json",
                        nlohmann::json{{"dataset", o.dataset.string()},
                                       {"objects", objects},
                                       {"rejected", rejected},
                                       {"timings_ms", {{"explore_frame", summary_json(explore_ms)},
                                                       {"watch_frame", summary_json(watch_ms)},
                                                       {"gamma_gpu", summary_json(gamma_ms)}}}}
                            .dump(1) + "\n");
  io::write_tum_trajectory(o.out / "trajectory.txt", trajectory);
  const Mesh mesh = marching_cubes(slam.volume().download(context));
  io::write_glb(o.out / "scene.glb", mesh, "scene", 0);
  io::write_ply(o.out / "scene.ply", mesh);
  io::write_text_atomic(o.out / "metrics.json",
                        nlohmann::json{{"frames", n},
                                       {"explore_frames", o.explore_frames},
                                       {"tracking_failures", tracking_failures},
                                       {"candidates", found.candidates.size()},
                                       {"verified", objects.size()},
                                       {"seconds", {{"discover", found.seconds}}}}
                                .dump(2) + "\n");
  progress.note(fmt::format("verify: {} of {} candidates moved; wrote {}", objects.size(), found.candidates.size(), o.out.string()));
}

}  // namespace slamm
