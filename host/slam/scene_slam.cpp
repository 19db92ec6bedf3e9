#include "host/slam/scene_slam.h"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "host/core/gpu_image.h"

namespace slamm {
namespace {

double sum_ms(const engine::Stream& s, std::string_view prefix) {
  double ms = 0;
  for (const auto& t : s.timings()) {
    if (t.name.starts_with(prefix)) ms += t.ms;
  }
  return ms;
}

}  // namespace

SceneSlam::SceneSlam(engine::Context& context, const Intrinsics& intrinsics, const SceneSlamConfig& config,
                     const Pose& initial)
    : context_(context),
      config_(config),
      preprocessor_(context, intrinsics, config.preprocess),
      volume_(context, config.volume),
      integrator_(context, intrinsics),
      raycaster_(context),
      tracker_(context, intrinsics, config.icp),
      reference_(context, intrinsics, config.preprocess),
      stream_(context),
      heal_mask_(context, static_cast<std::uint64_t>(intrinsics.width) * static_cast<std::uint64_t>(intrinsics.height) * 4u,
                 engine::MemoryIntent::DeviceLocal, "S_0 healing mask"),
      pose_(initial) {
  const int cast = config.reference_level;
  if (cast < 0 || cast >= static_cast<int>(config.icp.iterations.size())) {
    throw std::invalid_argument(fmt::format("reference level {} is not a pyramid level (0-2)", cast));
  }
  for (int l = 0; l < cast; ++l) {
    if (config.icp.iterations[static_cast<std::size_t>(l)] > 0) {
      throw std::invalid_argument(fmt::format(
          "reference level {} is coarser than ICP level {}, which has {} iterations (set them to 0)", cast, l,
          config.icp.iterations[static_cast<std::size_t>(l)]));
    }
  }
  stream_.begin();
  volume_.clear(stream_);
  stream_.submit_and_wait();
}

FrameReport SceneSlam::process_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                     const FrameHints& hints) {
  const auto start = std::chrono::steady_clock::now();
  FrameReport report;
  report.tracked_pose = pose_;  // what E starts from; it stays when there is no model yet

  preprocessor_.upload(depth, rgba);
  stream_.begin();
  preprocessor_.record(stream_);
  stream_.submit_and_wait();
  for (const auto& t : stream_.timings()) report.preprocess_ms += t.ms;

  // E: against the model as seen from the last pose. The first frame has no model yet.
  if (fused_ > 0) {
    const TrackResult r =
        tracker_.track(stream_, preprocessor_.tracking(), reference_.tracking(), pose_, hints.guess.value_or(pose_));
    report.track_ms = r.gpu_ms;
    report.tracked = r.ok;
    report.failure = r.failure;
    report.inlier_ratio = r.inlier_ratio;
    report.iterations = r.iterations;
    report.tracked_pose = r.world_from_live;
    if (r.ok) pose_ = r.world_from_live;
  }
  if (hints.known_pose) {
    pose_ = *hints.known_pose;
    report.tracked = true;
  }

  // F and Upsilon: fuse only frames whose pose is known (the first, or tracked ones); a frame
  // that failed to track keeps the last good pose and the model as it was. Without fusion the
  // model is still ray cast at the new pose: the next frame tracks against it.
  const bool fuse = hints.fusion == Fusion::on || fused_ == 0;
  if (fused_ == 0 || report.tracked) {
    stream_.begin();
    if (fuse) {
      integrator_.record(stream_, volume_, preprocessor_.raw_metres(), preprocessor_.level(0).normal,
                         preprocessor_.rgba(), nullptr, pose_, config_.range);
    }
    reference_.record(stream_, raycaster_, volume_, pose_, config_.range, config_.reference_level);
    stream_.submit_and_wait();
    report.integrate_ms = sum_ms(stream_, "integrate");
    report.raycast_ms = sum_ms(stream_, "raycast");
    if (fuse) ++fused_;
  }
  view_current_ = false;
  report.world_from_camera = pose_;
  cast_pose_.reset();
  ++frames_;
  report.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

const RaycastMaps& SceneSlam::virtual_view(double* gpu_ms) {
  if (gpu_ms) *gpu_ms = 0;
  if (reference_.cast_level() == 0) return reference_.level0();
  if (!view_current_) {
    if (!view_) view_.emplace(context_, reference_.level0().intrinsics);
    stream_.begin();
    raycaster_.record(stream_, volume_, *view_, pose_, config_.range);
    stream_.submit_and_wait();
    if (gpu_ms) *gpu_ms = sum_ms(stream_, "raycast");
    view_current_ = true;
  }
  return *view_;
}

FrameReport SceneSlam::view_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                  const Pose& world_from_camera) {
  const auto start = std::chrono::steady_clock::now();
  FrameReport report;
  preprocessor_.upload(depth, rgba);
  stream_.begin();
  preprocessor_.record_metric(stream_);
  const bool cast = !cast_pose_ || cast_pose_->matrix() != world_from_camera.matrix();
  if (cast) reference_.record(stream_, raycaster_, volume_, world_from_camera, config_.range);
  stream_.submit_and_wait();
  report.preprocess_ms = sum_ms(stream_, "") - sum_ms(stream_, "raycast");
  report.raycast_ms = sum_ms(stream_, "raycast");
  pose_ = world_from_camera;
  cast_pose_ = world_from_camera;
  report.tracked = true;
  report.tracked_pose = report.world_from_camera = pose_;
  ++frames_;
  report.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

FrameReport SceneSlam::heal_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                  const Pose& world_from_camera, const Image<std::uint32_t>& mask) {
  if (mask.width != depth.width || mask.height != depth.height) {
    throw std::invalid_argument("heal_frame: the mask's size differs from the frame's");
  }
  const auto start = std::chrono::steady_clock::now();
  FrameReport report;
  preprocessor_.upload(depth, rgba);
  upload_image(context_, heal_mask_, mask);
  stream_.begin();
  preprocessor_.record(stream_);  // fusion needs the normals too
  integrator_.record(stream_, volume_, preprocessor_.raw_metres(), preprocessor_.level(0).normal, preprocessor_.rgba(),
                     &heal_mask_, world_from_camera, config_.range, MaskUse::heal);
  reference_.record(stream_, raycaster_, volume_, world_from_camera, config_.range);
  stream_.submit_and_wait();
  report.integrate_ms = sum_ms(stream_, "integrate");
  report.raycast_ms = sum_ms(stream_, "raycast");
  report.preprocess_ms = sum_ms(stream_, "") - report.integrate_ms - report.raycast_ms;
  pose_ = world_from_camera;
  cast_pose_ = world_from_camera;
  report.tracked = true;
  report.tracked_pose = report.world_from_camera = pose_;
  ++frames_;
  ++fused_;
  report.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace slamm
