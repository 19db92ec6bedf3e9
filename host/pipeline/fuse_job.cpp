#include "host/pipeline/fuse_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "engine/context.h"
#include "host/core/input_error.h"
#include "host/core/stats.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_read_ahead.h"
#include "host/io/gltf_writer.h"
#include "host/io/image_io.h"
#include "host/io/ply_writer.h"
#include "host/io/preview_images.h"
#include "host/io/trajectory_io.h"
#include "host/mesh/marching_cubes.h"
#include "host/slam/raycaster.h"
#include "host/slam/scene_slam.h"
#include "host/slam/trajectory_metrics.h"
#include "host/slam/volume_fit.h"
#include "host/pipeline/summary_json.h"

namespace slamm {

void run_fuse(const FuseOptions& o) {
  const auto dataset = io::open_dataset(o.dataset, o.format, o.depth_scale);
  const std::size_t total = std::min(dataset->size(), o.max_frames.value_or(dataset->size()));
  std::error_code ec;
  std::filesystem::create_directories(o.out / "raycast", ec);
  if (ec) throw InputError(o.out, "cannot create the output folder");

  engine::Context context;
  const Intrinsics& k = dataset->intrinsics();
  const auto first = dataset->load(0);
  const Pose initial = first.ground_truth.value_or(Pose::Identity());
  SceneSlamConfig config;
  config.preprocess.depth_scale = static_cast<float>(dataset->depth_scale());
  if (o.photometric_weight) config.icp.photometric_weight = *o.photometric_weight;
  if (o.icp_iterations) config.icp.iterations = *o.icp_iterations;
  if (o.reference_level) config.reference_level = *o.reference_level;
  config.volume = fit_volume(first.depth, k, initial, config.preprocess, {.resolution = o.resolution, .side = o.volume_size});
  if (o.truncation_voxels) config.volume.truncation_voxels = *o.truncation_voxels;
  SceneSlam slam(context, k, config, initial);

  std::vector<io::StampedPose> trajectory;
  std::vector<std::optional<Pose>> truth;
  std::vector<double> preprocess_ms, track_ms, integrate_ms, raycast_ms, frame_ms, figure_ms;
  std::size_t failures = 0;
  const bool tty = isatty(fileno(stdout)) != 0;
  const auto start = std::chrono::steady_clock::now();
  // Frame i + 1 is read while frame i is tracked and fused; a bad frame's InputError comes
  // when its turn does.
  io::FrameReadAhead reader(*dataset, 1, total);
  for (std::size_t i = 0; i < total; ++i) {
    const auto frame = i == 0 ? first : reader.next();
    if (o.ground_truth_poses && !frame.ground_truth) {
      throw InputError(o.dataset, fmt::format("--ground-truth-poses, but frame {} has no pose", frame.id));
    }
    const FrameReport r =
        slam.process_frame(frame.depth, frame.rgba, {.known_pose = o.ground_truth_poses ? &*frame.ground_truth : nullptr});
    if (frame.ground_truth && i > 0 && truth.back()) {
      const Pose gt_step = truth.back()->inverse() * *frame.ground_truth;
      const Pose est_step = trajectory.back().pose.inverse() * r.world_from_camera;
      spdlog::debug("frame {}: ground-truth step {:.4f} m {:.3f} deg, estimated step {:.4f} m {:.3f} deg", frame.id,
                    gt_step.translation().norm(), rotation_degrees(gt_step), est_step.translation().norm(),
                    rotation_degrees(est_step));
    }
    if (frame.ground_truth) {
      const Pose error = frame.ground_truth->inverse() * r.tracked_pose;
      const Eigen::Vector3d t = error.translation() * 1000.0;
      spdlog::debug("frame {}: {} inliers {:.2f} iterations {} error {:.4f} m {:.2f} deg (camera frame {:.1f} {:.1f} {:.1f} mm)",
                    frame.id, r.tracked ? "tracked" : r.failure, r.inlier_ratio, r.iterations,
                    error.translation().norm(), rotation_degrees(error), t.x(), t.y(), t.z());
    }
    if (i > 0 && !r.tracked) ++failures;
    trajectory.push_back({frame.timestamp, r.world_from_camera});
    truth.push_back(frame.ground_truth);
    preprocess_ms.push_back(r.preprocess_ms);
    if (i > 0) track_ms.push_back(r.track_ms);
    integrate_ms.push_back(r.integrate_ms);
    raycast_ms.push_back(r.raycast_ms);
    frame_ms.push_back(r.frame_ms);
    if (i % static_cast<std::size_t>(o.raycast_every) == 0) {
      // E's reference is cast at its finest level (SceneSlamConfig); the full-resolution
      // figure is cast for the figure, and timed apart from the frame.
      double ms = 0;
      const auto view = read_back(context, slam.virtual_view(&ms));
      figure_ms.push_back(ms);
      io::write_image_atomic(o.out / "raycast" / fmt::format("{:06d}.png", i), io::intensity_preview(view.gray));
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string state = i == 0 ? "first frame" : r.tracked ? "tracking ok" : "LOST: " + r.failure;
    if (tty || (i + 1) % 10 == 0 || i + 1 == total) {
      std::fprintf(stdout, "%sframe %zu/%zu  %.1f fps  %s%s", tty ? "\r" : "", i + 1, total,
                   static_cast<double>(i + 1) / elapsed, state.c_str(), tty ? "\033[K" : "\n");
      std::fflush(stdout);
    }
  }
  if (tty) std::fprintf(stdout, "\n");

  io::write_tum_trajectory(o.out / "trajectory.txt", trajectory);
  const TsdfGrid grid = slam.volume().download(context);
  const Mesh mesh = marching_cubes(grid);
  io::write_glb(o.out / "scene.glb", mesh, "scene", 0);
  io::write_ply(o.out / "scene.ply", mesh);

  nlohmann::json metrics;
  metrics["frames"] = total;
  metrics["tracking_failures"] = failures;
  metrics["device"] = context.info().name;
  metrics["resolution"] = o.resolution;
  metrics["volume_side_m"] = config.volume.side;
  const Eigen::Vector3d origin = config.volume.world_from_volume.translation();
  metrics["volume_origin_m"] = {origin.x(), origin.y(), origin.z()};
  metrics["mesh_triangles"] = mesh.indices.size() / 3;
  metrics["ms"] = {{"preprocess", summary_json(preprocess_ms)}, {"track", summary_json(track_ms)},
                   {"integrate", summary_json(integrate_ms)},   {"raycast", summary_json(raycast_ms)},
                   {"frame_total", summary_json(frame_ms)}, {"figure_raycast", summary_json(figure_ms)}};
  if (dataset->has_ground_truth()) {
    std::vector<Pose> estimate;
    for (const auto& stamped : trajectory) estimate.push_back(stamped.pose);
    const TrajectoryErrors e = trajectory_errors(estimate, truth);
    metrics["ate_rmse_m"] = e.ate_rmse_m;
    metrics["ate_rmse_aligned_m"] = e.ate_rmse_aligned_m;
    metrics["rpe_trans_rmse_m"] = e.rpe_trans_rmse_m;
    metrics["rpe_rot_rmse_deg"] = e.rpe_rot_rmse_deg;
  }
  io::write_text_atomic(o.out / "metrics.json", metrics.dump(2) + "\n");
  fmt::print("{} frames, {} tracking failures{}; wrote {}\n", total, failures,
             metrics.contains("ate_rmse_m") ? fmt::format(", ATE {:.4f} m", metrics["ate_rmse_m"].get<double>()) : "",
             o.out.string());
}

}  // namespace slamm
