// Which pixels of a live frame an object's learner leaves to the robot. The self-mask
// (host/verify/robot_self_mask.h) marks every pixel within a few pixels of a link, since the
// sensor smears a link's silhouette and the links' shapes are not exact; grown by a margin
// more for a finger touching the object, it covered nearly all of a small object held between
// the fingers (the default scene's figure, 3 cm across at 0.8 m, kept a strip a few pixels
// wide). A pixel whose depth reading is clearly nearer than every link surface within that
// reach is in front of the robot - the held object - and stays the object's; one at a link's
// depth or behind it stays the robot's.
#pragma once

#include <cstdint>

#include "host/core/image.h"

namespace slamm::objects {

struct RobotExclusionParams {
  int margin_px = 6;  // beyond the self-mask's own dilation
  // Nearer than every link within reach by this much. Not the noise's 3 sigma (~6 mm at 1 m):
  // at 6 mm the pixels on a finger's edge that mix its depth with the held object's in front
  // of it came through, and the default scene's grasped figure was 2.2 mm off its true shape
  // (1.1 mm at 15 mm, which also leaves room for a real arm's calibration).
  double in_front_m = 0.015;
};

// Non-zero where the robot may be. `robot`: the self-mask (non-zero = robot, the value its
// nearest surface's depth in mm); empty, or without a robot pixel, gives an empty result
// (nothing excluded). `depth` has the frame's raw readings (0 = none), `depth_scale` metres
// per unit.
Image<std::uint32_t> robot_exclusion(const Image<std::uint32_t>& robot, const Image<std::uint16_t>& depth,
                                     float depth_scale, const RobotExclusionParams& params = {});

}  // namespace slamm::objects
