#include "host/pipeline/motion_watch.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "host/core/gpu_image.h"

namespace slamm {

MotionWatch::MotionWatch(engine::Context& context, const sim::Scene& scene, const robot::RobotModel& robot,
                         const Intrinsics& intrinsics, const MotionParams& params)
    : context_(context),
      detector_(context, intrinsics, params),
      self_mask_(std::in_place, context, scene, robot),
      exclude_(context,
               static_cast<std::uint64_t>(intrinsics.width) * static_cast<std::uint64_t>(intrinsics.height) * 4,
               engine::MemoryIntent::DeviceLocal, "robot self-mask"),
      stream_(context) {}

MotionWatch::MotionWatch(engine::Context& context, const Intrinsics& intrinsics, const MotionParams& params)
    : context_(context),
      detector_(context, intrinsics, params),
      exclude_(context, 4, engine::MemoryIntent::DeviceLocal, "no self-mask"),
      robot_mask_(intrinsics.width, intrinsics.height, 0),
      stream_(context) {}

MotionSegmentation MotionWatch::observe(SceneSlam& slam, const robot::RobotState& joints) {
  if (!self_mask_) throw std::logic_error("MotionWatch::observe: made without a robot");
  robot_mask_ = self_mask_->render(joints, slam.pose());
  upload_image(context_, exclude_, robot_mask_);
  return detect(slam, &exclude_);
}

MotionSegmentation MotionWatch::observe(SceneSlam& slam) { return detect(slam, nullptr); }

MotionSegmentation MotionWatch::detect(SceneSlam& slam, const engine::Buffer* exclude) {
  stream_.begin();
  detector_.record(stream_, slam.virtual_view(), slam.live().raw_metres(), slam.live().level(0).intensity, exclude);
  stream_.submit_and_wait();
  gpu_ms_ = 0;
  for (const auto& t : stream_.timings()) gpu_ms_ += t.ms;
  return motion_regions(detector_.read_back(), detector_.params());
}

Image<std::uint32_t> healing_mask(const cv::Mat1b& motion, const Image<std::uint32_t>& robot_mask, int margin_px) {
  if (motion.cols != robot_mask.width || motion.rows != robot_mask.height) {
    throw std::invalid_argument("healing_mask: the motion mask's size differs from the robot mask's");
  }
  cv::Mat1b grown;
  const int side = 2 * margin_px + 1;
  cv::dilate(motion, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {side, side}));
  Image<std::uint32_t> mask(motion.cols, motion.rows);
  for (int y = 0; y < motion.rows; ++y) {
    for (int x = 0; x < motion.cols; ++x) mask.at(x, y) = grown(y, x) != 0 && robot_mask.at(x, y) == 0 ? 2u : 0u;
  }
  return mask;
}

cv::Mat1b FreshMotion::operator()(const cv::Mat1b& motion) {
  if (outside_baseline_.empty()) {
    cv::Mat1b baseline;
    cv::dilate(motion, baseline, cv::Mat(), {-1, -1}, 3);
    cv::bitwise_not(baseline, outside_baseline_);
  }
  cv::Mat1b fresh;
  cv::bitwise_and(motion, outside_baseline_, fresh);
  return fresh;
}

}  // namespace slamm
