#include "host/objects/object_learner.h"

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>
#include <stdexcept>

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
    : intrinsics_(intrinsics), plane_(plane), config_(config), model_(context, intrinsics, box, config.model) {}

int ObjectLearner::seed(const std::vector<LearnerFrame>& frames, const std::vector<cv::Mat1i>& labels, int label) {
  if (frames.size() != labels.size()) throw std::invalid_argument("ObjectLearner::seed: one label map per frame");
  int fused = 0;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    cv::Mat1b region;
    cv::compare(labels[t], label, region, cv::CMP_EQ);
    const cv::Mat1b mask = object_pixels(*frames[t].depth, intrinsics_, frames[t].world_from_camera, plane_, region,
                                         {}, config_.pixels);
    fused += model_.fuse(*frames[t].depth, *frames[t].rgba, mask, frames[t].world_from_camera).fused;
  }
  return fused;
}

bool ObjectLearner::reacquire(const LearnerFrame& frame, const cv::Mat1b& silhouette, const Eigen::Vector3d& centroid,
                              const Image<std::uint32_t>& exclude, const cv::Mat1b& moved) {
  cv::Mat1b region = dilated(silhouette, config_.search_px);
  if (!moved.empty()) cv::bitwise_and(region, moved, region);
  const cv::Mat1b found =
      object_pixels(*frame.depth, intrinsics_, frame.world_from_camera, plane_, region, exclude, config_.pixels);
  // Most of the object must be in view again: a sliver under the retreating hand would drag
  // the model onto it.
  if (cv::countNonZero(found) < std::max(config_.model.min_pixels, cv::countNonZero(silhouette) / 2)) return false;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double n = 0;
  const Intrinsics& k = intrinsics_;
  for (int y = 0; y < found.rows; ++y) {
    for (int x = 0; x < found.cols; ++x) {
      if (!found(y, x)) continue;
      const double z = frame.depth->at(x, y) * static_cast<double>(config_.pixels.depth_scale);
      c += Eigen::Vector3d((x - static_cast<double>(k.cx)) / static_cast<double>(k.fx) * z,
                           (y - static_cast<double>(k.cy)) / static_cast<double>(k.fy) * z, z);
      ++n;
    }
  }
  c /= n;
  model_.shift(frame.world_from_camera.linear() * (c - centroid));
  ++reacquisitions_;
  return true;
}

ObjectFrameReport ObjectLearner::observe(const LearnerFrame& frame, const Image<std::uint32_t>& robot,
                                         const cv::Mat1b& moved) {
  auto prediction = model_.predict(frame.world_from_camera);
  if (prediction.silhouette.empty()) {
    ++frames_lost_;
    ++lost_reasons_["the model is empty"];
    return {.failure = "the model is empty"};
  }
  Image<std::uint32_t> exclude;
  if (!robot.pixels.empty()) exclude = from_mat(dilated(to_mat(robot), config_.robot_margin_px));
  const auto pixels_in = [&](const cv::Mat1b& silhouette) {
    return object_pixels(*frame.depth, intrinsics_, frame.world_from_camera, plane_,
                         dilated(silhouette, config_.inflate_px), exclude, config_.pixels);
  };
  last_mask_ = pixels_in(prediction.silhouette);
  if (lost_streak_ > 0 && reacquire(frame, prediction.silhouette, prediction.centroid, exclude, moved)) {
    prediction = model_.predict(frame.world_from_camera);
    last_mask_ = pixels_in(prediction.silhouette);
  }
  const cv::Mat1b& silhouette = prediction.silhouette;
  ObjectFrameReport report = model_.track_and_fuse(*frame.depth, *frame.rgba, last_mask_, frame.world_from_camera);
  spdlog::debug("object learner: silhouette {} px, object {} px, tracked {} ({:.0f} % inliers) {}",
                cv::countNonZero(silhouette), report.pixels, report.tracked, 100 * report.inlier_share, report.failure);
  (report.tracked ? frames_tracked_ : frames_lost_) += 1;
  lost_streak_ = report.tracked ? 0 : lost_streak_ + 1;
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
