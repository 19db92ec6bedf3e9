#include "host/objects/object_learner.h"

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>
#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "host/core/back_projection.h"
#include "host/objects/mask_image.h"

namespace slamm::objects {
namespace {

cv::Mat1b dilated(const cv::Mat1b& m, int px) {
  if (px <= 0) return m.clone();
  cv::Mat1b out;
  cv::dilate(m, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * px + 1, 2 * px + 1}));
  return out;
}

}  // namespace

ObjectLearner::ObjectLearner(engine::Context& context, const Intrinsics& intrinsics, const OrientedBox& box,
                             const discovery::SupportPlane& plane, const ObjectLearnerConfig& config)
    : intrinsics_(intrinsics),
      plane_(plane),
      config_(config),
      model_(context, intrinsics, box, config.model) {
  if (config.use_appearance) appearance_.emplace(context, intrinsics.width, intrinsics.height, config.appearance);
}

cv::Mat1b ObjectLearner::mask_from(const LearnerFrame& frame, const cv::Mat1b& silhouette,
                                   const Image<std::uint32_t>& exclude) {
  last_domain_ = dilated(silhouette, config_.inflate_px);
  cv::Mat1b mask =
      object_pixels(*frame.depth, intrinsics_, frame.world_from_camera, plane_, last_domain_, exclude, config_.pixels);
  if (!appearance_ || !appearance_->ready()) return mask;
  cv::Mat1b both;
  cv::bitwise_and(mask, appearance_->segment(*frame.rgba, silhouette, last_domain_), both);
  return cv::countNonZero(both) >= config_.min_appearance_share * cv::countNonZero(mask) ? both : mask;
}

int ObjectLearner::seed(const std::vector<LearnerFrame>& frames, const std::vector<cv::Mat1i>& labels, int label) {
  if (frames.size() != labels.size()) throw std::invalid_argument("ObjectLearner::seed: one label map per frame");
  int fused = 0;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    cv::Mat1b region;
    cv::compare(labels[t], label, region, cv::CMP_EQ);
    const cv::Mat1b mask = object_pixels(*frames[t].depth, intrinsics_, frames[t].world_from_camera, plane_, region,
                                         {}, config_.pixels);
    const bool ok = model_.fuse(*frames[t].depth, *frames[t].rgba, mask, frames[t].world_from_camera).fused;
    if (ok && appearance_) appearance_->learn(*frames[t].rgba, mask, dilated(region, config_.inflate_px));
    fused += ok;
  }
  return fused;
}

bool ObjectLearner::reacquire(const LearnerFrame& frame, const Image<std::uint32_t>& exclude, const cv::Mat1b& moved) {
  const Pose lost_at = model_.world_from_object();
  model_.place(last_tracked_);
  const auto last = model_.predict(frame.world_from_camera);
  cv::Mat1b region = dilated(last.silhouette, config_.search_px);
  if (!moved.empty()) cv::bitwise_and(region, moved, region);
  const cv::Mat1b found =
      object_pixels(*frame.depth, intrinsics_, frame.world_from_camera, plane_, region, exclude, config_.pixels);
  // The largest blob: another object the robot moved may be in the search region too.
  cv::Mat1i blobs, stats;
  cv::Mat1d centres;
  const int n = cv::connectedComponentsWithStats(found, blobs, stats, centres, 8, CV_32S);
  int best = 0;
  for (int b = 1; b < n; ++b) {
    if (best == 0 || stats(b, cv::CC_STAT_AREA) > stats(best, cv::CC_STAT_AREA)) best = b;
  }
  // Most of the object must be in view again: a sliver under the retreating hand would drag
  // the model onto it.
  const int needed = std::max(config_.model.min_pixels, cv::countNonZero(last.silhouette) / 2);
  if (best == 0 || stats(best, cv::CC_STAT_AREA) < needed) {
    model_.place(lost_at);
    return false;
  }
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double count = 0;
  for (int y = 0; y < found.rows; ++y) {
    for (int x = 0; x < found.cols; ++x) {
      if (blobs(y, x) != best) continue;
      const double z = frame.depth->at(x, y) * static_cast<double>(config_.pixels.depth_scale);
      c += camera_point(intrinsics_, x, y, z);
      ++count;
    }
  }
  c /= count;
  model_.place(Eigen::Translation3d(frame.world_from_camera.linear() * (c - last.centroid)) * last_tracked_);
  ++reacquisitions_;
  return true;
}

Pose ObjectLearner::aligned(const LearnerFrame& frame, const ObjectModel::Prediction& prediction,
                             const Pose& predicted_at, const Pose& estimate, const Image<std::uint32_t>& exclude) {
  // The predicted outline moves with E's estimate (the outline of the surface at the new pose
  // is nearly the same points for a frame's motion).
  const Pose motion = estimate * predicted_at.inverse();
  std::vector<Eigen::Vector3d> outline;
  outline.reserve(prediction.outline.size());
  for (const Eigen::Vector3d& p : prediction.outline) outline.push_back(motion * (frame.world_from_camera * p));
  const ContourAlignment a = align_contour(outline, last_mask_, exclude.pixels.empty() ? cv::Mat1b() : to_mat(exclude),
                                           intrinsics_, frame.world_from_camera, plane_, config_.contour);
  spdlog::debug("contour alignment: {} points, {:.2f} -> {:.2f} px, {}", a.points, a.residual_before_px,
                a.residual_after_px, a.applied ? "applied" : a.failure);
  frames_contour_aligned_ += a.applied;
  return a.correction * estimate;
}

bool ObjectLearner::still_untouched(const cv::Mat1b& silhouette, const cv::Mat1b& moved) {
  if (moved.empty() || !at_rest_) return at_rest_ = false;
  cv::Mat1b touched;
  cv::bitwise_and(dilated(silhouette, config_.inflate_px), moved, touched);
  return at_rest_ = cv::countNonZero(touched) == 0;
}

void ObjectLearner::checkpoint() {
  checkpoint_ = Checkpoint{model_.snapshot(), last_tracked_, std::nullopt, last_mask_.clone()};
  if (appearance_) checkpoint_->histograms = appearance_->histograms();
}

int ObjectLearner::roll_back() {
  if (!checkpoint_) throw std::logic_error("ObjectLearner::roll_back without a checkpoint");
  const int undone = model_.frames_fused() - checkpoint_->model.frames_fused;
  model_.restore(checkpoint_->model);
  last_tracked_ = checkpoint_->last_tracked;
  last_mask_ = checkpoint_->last_mask.clone();
  if (appearance_ && checkpoint_->histograms) appearance_->restore(*checkpoint_->histograms);
  lost_streak_ = 0;
  come_to_rest();
  return undone;
}

ObjectFrameReport ObjectLearner::observe(const LearnerFrame& frame, const Image<std::uint32_t>& robot,
                                         const cv::Mat1b& moved, const Pose* guess) {
  const auto start = std::chrono::steady_clock::now();
  model_.take_raycast_ms();  // casts before this frame (seeding) are not its
  ObjectFrameReport report = learn(frame, robot, moved, guess);
  report.gpu.raycast = model_.take_raycast_ms();
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  report.host_ms = std::max(0.0, wall - report.gpu.total());
  return report;
}

ObjectFrameReport ObjectLearner::learn(const LearnerFrame& frame, const Image<std::uint32_t>& robot,
                                       const cv::Mat1b& moved, const Pose* guess) {
  if (guess) {
    model_.place(*guess);
    at_rest_ = false;
  }
  auto prediction = model_.predict(frame.world_from_camera);
  if (prediction.silhouette.empty()) {
    ++frames_lost_;
    ++lost_reasons_["the model is empty"];
    return {.failure = "the model is empty"};
  }
  const Image<std::uint32_t> exclude = robot_exclusion(robot, *frame.depth, config_.pixels.depth_scale, config_.robot);
  last_mask_ = mask_from(frame, prediction.silhouette, exclude);
  bool found = false;
  if (lost_streak_ > 0 && !guess) {
    // Predicted again either way: the search casts from where the object was last tracked.
    found = reacquire(frame, exclude, moved);
    prediction = model_.predict(frame.world_from_camera);
    if (found) last_mask_ = mask_from(frame, prediction.silhouette, exclude);
  }
  const int predicted_pixels = cv::countNonZero(prediction.silhouette);
  const bool visible = cv::countNonZero(last_mask_) >= config_.min_visible_share * predicted_pixels;
  ObjectFrameReport report;
  if (still_untouched(prediction.silhouette, moved)) {
    // Where the model's frame was set: fused at T_wi as it is, no E (see at_rest_). Its pose is
    // known whether or not the frame shows enough of it to fuse.
    if (visible) report = model_.fuse(*frame.depth, *frame.rgba, last_mask_, frame.world_from_camera);
    report.tracked = true;
  } else {
    // From a guess (the hand's kinematics) E needs no coarse level: the carried object shows few
    // pixels past the fingers, and at level 2 they fell under min_inliers on most frames. The
    // guess guides E: where E cannot confirm a pose (the sides the hand turns into view, which
    // the model has not seen) the frame is fused where the hand holds the object.
    TrackOptions options{.fuse = visible,
                         .motion_scale = found ? config_.reacquired_motion_scale : 1.0,
                         .coarsest_level = guess ? 1 : 2,
                         .guided = guess != nullptr};
    if (!guess && config_.align_contour) {
      options.refine = [&, predicted_at = model_.world_from_object()](const Pose& estimate) {
        return aligned(frame, prediction, predicted_at, estimate, exclude);
      };
    }
    report = model_.track_and_fuse(*frame.depth, *frame.rgba, last_mask_, frame.world_from_camera, options);
  }
  frames_at_guess_ += report.at_prediction;
  spdlog::debug("object learner: silhouette {} px, object {} px, tracked {} ({:.0f} % inliers) {}",
                predicted_pixels, report.pixels, report.tracked, 100 * report.inlier_share, report.failure);
  (report.tracked ? frames_tracked_ : frames_lost_) += 1;
  lost_streak_ = report.tracked ? 0 : lost_streak_ + 1;
  if (report.tracked) last_tracked_ = model_.world_from_object();
  if (report.fused && appearance_) appearance_->learn(*frame.rgba, last_mask_, last_domain_);
  if (!report.tracked) {
    // Numbers differ from frame to frame; the kind of failure does not.
    std::string kind = report.failure;
    for (char& c : kind) {
      if (c >= '0' && c <= '9') c = '#';
    }
    ++lost_reasons_[kind];
  }
  return report;
}

}  // namespace slamm::objects
