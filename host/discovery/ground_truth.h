// Ground-truth instance masks, as the simulator writes them (frame-NNNNNN.mask.png, 16-bit):
// 0 = floor, table, decals (the paper sheet) and misses; 1..N = the scene's objects;
// kRobotMaskBase + l = robot link l (host/sim/render_world.h, object_mask_id / robot_mask_id).
// Only evaluation reads them: no segmentation method may.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace slamm::discovery {

using MaskVideo = std::vector<cv::Mat_<std::uint16_t>>;

inline constexpr std::uint16_t kRobotMaskBase = 1000;

inline bool is_object_id(std::uint16_t id) noexcept { return id >= 1 && id < kRobotMaskBase; }
inline bool is_robot_id(std::uint16_t id) noexcept { return id >= kRobotMaskBase; }

}  // namespace slamm::discovery
