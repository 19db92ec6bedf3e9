// Gamma on the live frames of a run (DESIGN.md section 5): the robot's self-mask from its joint
// state, the per-pixel comparison of the live frame with S_0's virtual view at the live pose
// (SceneSlam's last frame), and the cleaned motion regions with their contours.
#pragma once

#include <optional>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/stream.h"
#include "host/slam/scene_slam.h"
#include "host/verify/motion_contours.h"
#include "host/verify/motion_detector.h"
#include "host/verify/robot_self_mask.h"

namespace slamm {

class MotionWatch {
 public:
  MotionWatch(engine::Context& context, const sim::Scene& scene, const robot::RobotModel& robot,
              const Intrinsics& intrinsics, const MotionParams& params = {});
  // Without a robot in view (a recorded sequence): nothing is left out.
  MotionWatch(engine::Context& context, const Intrinsics& intrinsics, const MotionParams& params = {});

  // The motion regions of SceneSlam's last frame, with the robot (at `joints`, seen from the
  // frame's pose) left out.
  MotionSegmentation observe(SceneSlam& slam, const robot::RobotState& joints);
  // The same without a robot (the constructor without one).
  MotionSegmentation observe(SceneSlam& slam);

  double gpu_ms() const noexcept { return gpu_ms_; }  // of the last observe
  // The robot's self-mask of the last observe (1 = robot).
  const Image<std::uint32_t>& robot_mask() const noexcept { return robot_mask_; }

 private:
  engine::Context& context_;
  MotionDetector detector_;
  std::optional<RobotSelfMask> self_mask_;
  engine::Buffer exclude_;
  Image<std::uint32_t> robot_mask_;
  engine::Stream stream_;
  double gpu_ms_ = 0;

  MotionSegmentation detect(SceneSlam& slam, const engine::Buffer* exclude);
};

// SceneSlam::heal_frame's mask once a manipulation is over: 2 (forget and take this frame)
// where Gamma sees the scene differ from S_0, dilated by `margin_px` so that the moved surfaces'
// rims go too, and 0 elsewhere - what did not change is not fused again (the head's pose from
// its joint is close to SLAM's, not equal), nor the robot (its pixels never count as motion).
Image<std::uint32_t> healing_mask(const cv::Mat1b& motion, const Image<std::uint32_t>& robot_mask, int margin_px = 5);

// The motion that is new since a watch began, as evidence: what Gamma already finds in the
// watch's first frame (noise, what S_0 missed, what an earlier manipulation moved), dilated by
// 3 px, never counts. One per watch; the first call sets the baseline.
class FreshMotion {
 public:
  cv::Mat1b operator()(const cv::Mat1b& motion);

 private:
  cv::Mat1b outside_baseline_;  // 255 where the first frame showed no motion
};

}  // namespace slamm
