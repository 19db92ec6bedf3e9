#include "host/objects/object_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host/core/back_projection.h"
#include "host/core/gpu_image.h"
#include "host/mesh/marching_cubes.h"
#include "host/mesh/mesh_components.h"
#include "host/objects/object_pixels.h"

#include <opencv2/imgproc.hpp>

namespace slamm::objects {
namespace {

// Window corners and sizes are multiples of 8: the three pyramid levels halve exactly, and the
// packed depth has whole words.
constexpr int kWindowAlign = 8;

double device_ms(const engine::Stream& s) {
  double ms = 0;
  for (const auto& t : s.timings()) ms += t.ms;
  return ms;
}

}  // namespace

IcpParams ObjectModelConfig::object_icp_params() {
  IcpParams p;
  p.max_distance = {0.02f, 0.04f, 0.06f};  // an object moves millimetres per frame, and its neighbours are near
  p.min_inlier_ratio = 0;                  // judged on the object's own pixels (min_inlier_share)
  // Checked at every level: at level 2 a 1200-pixel object has 75 pixels. What share of the
  // object's pixels must agree is ObjectModelConfig::min_inlier_share's rule, at level 0.
  p.min_inliers = 20;
  p.iterations = {20, 8, 6};
  p.converged_step = {5e-6, 2e-5, 5e-5};
  // A cylinder turning about its axis, a sphere about any: the geometry cannot see it, and
  // neither can the photometric term on a plain colour. Damping leaves such a direction where
  // it was instead of failing the whole frame; the directions the data constrain converge as
  // before (the damping is a thousandth of their curvature).
  p.damping = 0.05;
  p.min_eigenvalue = 0;
  // The object's motion is judged by ObjectModelConfig's own rule, in the world.
  p.max_translation = 1e9;
  p.max_rotation_deg = 360;
  return p;
}

TsdfVolumeConfig object_volume(const OrientedBox& box, const ObjectModelConfig& config) {
  const double side = box.extents.maxCoeff() + 2 * config.margin;
  const int n = 8 * static_cast<int>(std::ceil(side / config.voxel / 8));
  if (n > config.max_resolution) {
    throw std::invalid_argument(fmt::format("object model: a box of {:.2f} m needs {} voxels per side, more than {}",
                                            box.extents.maxCoeff(), n, config.max_resolution));
  }
  TsdfVolumeConfig v;
  v.resolution = n;
  v.side = n * config.voxel;
  Pose corner = Pose::Identity();
  corner.linear() = box.axes;
  corner.translation() = box.centre - box.axes * Eigen::Vector3d::Constant(v.side / 2);
  v.world_from_volume = corner;
  // Objects keep KinectFusion's free space everywhere, as their models were fused before the
  // scene dropped it for speed: a weight of free space seen around the object resists a frame
  // fused a little off. On the second scene, fusing it only in surface bricks left the purple
  // cube at 3.5 mm (p90 15 mm; 1.05 mm fusing it everywhere), though the green book, whose
  // model swings between 0.8 and 2.7 mm with any small change, came out at 1.7 mm (2.7).
  // An object's volume is small, so this costs little.
  v.fuse_all_free_space = true;
  return v;
}

ObjectModel::ObjectModel(engine::Context& context, const Intrinsics& intrinsics, const OrientedBox& box,
                         const ObjectModelConfig& config)
    : context_(context),
      config_(config),
      intrinsics_(intrinsics),
      preprocessor_(context, intrinsics, config.preprocess),
      volume_(context, object_volume(box, config)),
      integrator_(context, intrinsics),
      raycaster_(context),
      tracker_(context, intrinsics, config.icp),
      reference_(context, intrinsics, config.preprocess),
      stream_(context) {
  stream_.begin();
  volume_.clear(stream_);
  stream_.submit_and_wait();
}

PixelWindow ObjectModel::volume_window(const Pose& object_from_camera) const {
  const Pose camera_from_volume = object_from_camera.inverse() * volume_.config().world_from_volume;
  const double side = volume_.config().side;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p = camera_from_volume * Eigen::Vector3d((c & 1) * side, (c >> 1 & 1) * side, (c >> 2 & 1) * side);
    // A corner at or behind the camera's plane projects nowhere useful: cast the whole image.
    if (p.z() < 0.05) return full_window(intrinsics_);
    const double u = double{intrinsics_.fx} * p.x() / p.z() + double{intrinsics_.cx};
    const double v = double{intrinsics_.fy} * p.y() / p.z() + double{intrinsics_.cy};
    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  return aligned_window(x0, y0, x1, y1, config_.window_margin_px, kWindowAlign, intrinsics_);
}

void ObjectModel::use_window(const PixelWindow& window) {
  window_ = config_.windowed ? window : full_window(intrinsics_);
  if (window_.empty()) return;
  const Intrinsics k = in_window(intrinsics_, window_);
  preprocessor_.set_window(k);
  reference_.set_window(k);
  integrator_.set_window(k);
}

void ObjectModel::restore(const Snapshot& snapshot) {
  volume_.upload(context_, snapshot.grid);
  frames_fused_ = snapshot.frames_fused;
  place(snapshot.world_from_object);  // the next track needs a prediction of the restored model
}

void ObjectModel::place(const Pose& world_from_object) {
  world_from_object_ = world_from_object;
  predicted_ = false;
}

ObjectModel::Prediction ObjectModel::predict(const Pose& world_from_camera) {
  if (frames_fused_ == 0) return {};
  predicted_object_from_camera_ = world_from_object_.inverse() * world_from_camera;
  predicted_ = true;
  Prediction p;
  p.silhouette = cv::Mat1b(intrinsics_.height, intrinsics_.width, std::uint8_t{0});
  use_window(volume_window(predicted_object_from_camera_));
  if (window_.empty()) return p;  // out of view: nothing to see
  stream_.begin();
  reference_.record(stream_, raycaster_, volume_, predicted_object_from_camera_);
  stream_.submit_and_wait();
  raycast_ms_ += device_ms(stream_);
  const Image<float> depth = download_image<float>(context_, reference_.level0().depth, window_.width, window_.height);
  double n = 0;
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const double z = depth.at(x, y);
      if (!(z > 0)) continue;
      const int u = window_.x + x, v = window_.y + y;
      p.silhouette(v, u) = 255;
      p.centroid += camera_point(intrinsics_, u, v, z);
      ++n;
    }
  }
  if (n > 0) p.centroid /= n;
  const cv::Rect box(window_.x, window_.y, window_.width, window_.height);
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const double z = depth.at(x, y);
      if (!(z > 0)) continue;
      const int u = window_.x + x, v = window_.y + y;
      const auto inside = [&](int du, int dv) {
        const cv::Point q(u + du, v + dv);
        return box.contains(q) && p.silhouette(q) != 0;
      };
      if (inside(-1, 0) && inside(1, 0) && inside(0, -1) && inside(0, 1)) continue;
      p.outline.push_back(camera_point(intrinsics_, u, v, z));
    }
  }
  return p;
}

Mesh ObjectModel::mesh() const {
  return keep_large_components(marching_cubes(download(), 0.0f, config_.mesh_min_weight),
                               config_.mesh_min_component_share);
}

Image<float> ObjectModel::predicted_gray() const {
  Image<float> full(intrinsics_.width, intrinsics_.height, 0.0f);
  if (window_.empty()) return full;
  const auto gray = download_image<float>(context_, reference_.level0().gray, window_.width, window_.height);
  for (int y = 0; y < gray.height; ++y) {
    for (int x = 0; x < gray.width; ++x) full.at(window_.x + x, window_.y + y) = gray.at(x, y);
  }
  return full;
}

ObjectFrameReport ObjectModel::upload(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                      const cv::Mat1b& mask) {
  ObjectFrameReport report;
  if (window_.empty()) {
    report.failure = "out of view";
    return report;
  }
  const cv::Rect box(window_.x, window_.y, window_.width, window_.height);
  report.pixels = cv::countNonZero(mask(box));
  if (report.pixels < config_.min_pixels) {
    report.failure = fmt::format("{} object pixels (fewer than {})", report.pixels, config_.min_pixels);
    return report;
  }
  preprocessor_.upload(masked_depth(crop(depth, window_), mask(box)), crop(rgba, window_));
  stream_.begin();
  preprocessor_.record(stream_);
  stream_.submit_and_wait();
  report.gpu.preprocess = device_ms(stream_);
  return report;
}

void ObjectModel::record_fusion(const Pose& object_from_camera) {
  stream_.begin();
  integrator_.record(stream_, volume_, preprocessor_.raw_metres(), preprocessor_.level(0).normal,
                     preprocessor_.rgba(), nullptr, object_from_camera);
  stream_.submit_and_wait();
  ++frames_fused_;
  predicted_ = false;  // the model changed: the next track needs a fresh prediction
}

ObjectFrameReport ObjectModel::fuse(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                    const cv::Mat1b& mask, const Pose& world_from_camera) {
  // The object stands still in these frames: the window is around its pixels.
  const cv::Rect r = cv::boundingRect(mask);
  use_window(aligned_window(r.x, r.y, r.x + r.width - 1, r.y + r.height - 1, config_.window_margin_px, kWindowAlign,
                            intrinsics_));
  ObjectFrameReport report = upload(depth, rgba, mask);
  if (!report.failure.empty()) return report;
  record_fusion(world_from_object_.inverse() * world_from_camera);
  report.gpu.integrate = device_ms(stream_);
  report.fused = true;
  return report;
}

std::string ObjectModel::implausible(const TrackResult& r, double inlier_share, const Pose& world_from_object,
                                     const TrackOptions& options) const {
  if (!r.ok) return r.failure;
  if (inlier_share < config_.min_inlier_share) {
    return fmt::format("only {:.0f} % of the object's pixels are inliers", 100 * inlier_share);
  }
  const Pose motion = world_from_object * world_from_object_.inverse();  // in the world
  // About the object's centre, not the world's origin.
  const Eigen::Vector3d c = centre();
  const double moved = (motion * c - c).norm();
  const double turned = rotation_degrees(motion);
  if (options.guided && (moved > config_.guide_max_translation || turned > config_.guide_max_rotation_deg)) {
    return fmt::format("E strayed {:.1f} mm / {:.1f} deg from the guide", 1000 * moved, turned);
  }
  if (moved > options.motion_scale * config_.max_translation || turned > options.motion_scale * config_.max_rotation_deg) {
    return fmt::format("implausible object motion of {:.3f} m / {:.1f} deg", moved, turned);
  }
  return {};
}

Eigen::Vector3d ObjectModel::centre() const {
  return world_from_object_ * (volume_.config().world_from_volume * Eigen::Vector3d::Constant(volume_.config().side / 2));
}

ObjectFrameReport ObjectModel::track_and_fuse(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                              const cv::Mat1b& mask, const Pose& world_from_camera,
                                              const TrackOptions& options) {
  if (!predicted_) throw std::logic_error("ObjectModel::track_and_fuse needs predict() at the frame's pose first");
  ObjectFrameReport report = upload(depth, rgba, mask);
  if (!report.failure.empty()) return report;
  // The camera stands still in the world; the object moves: E estimates the camera in the
  // object's frame, from the prediction (where the object was in the last frame).
  const TrackResult r = tracker_.track(stream_, preprocessor_.tracking(), reference_.tracking(), predicted_object_from_camera_,
                                       predicted_object_from_camera_, options.coarsest_level);
  report.gpu.track = r.gpu_ms;
  report.inlier_share = r.inliers / report.pixels;
  const Pose estimate = orthonormalized(world_from_camera * r.world_from_live.inverse());
  report.failure = implausible(r, report.inlier_share, estimate, options);
  if (!report.failure.empty() && !options.guided) return report;
  report.tracked = true;
  report.at_prediction = !report.failure.empty();
  if (!report.at_prediction) world_from_object_ = options.refine ? options.refine(estimate) : estimate;
  const Pose object_from_camera = world_from_object_.inverse() * world_from_camera;
  if (options.fuse) {
    record_fusion(object_from_camera);
    report.gpu.integrate = device_ms(stream_);
    report.fused = true;
  }
  return report;
}

}  // namespace slamm::objects
