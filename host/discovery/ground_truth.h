// Ground-truth instance masks, as the simulator writes them (frame-NNNNNN.mask.png, 16-bit):
// 0 = floor, table and misses; 1..N = the scene's objects; kDecalMaskBase + d = decal d (the paper
// sheet); kRobotMaskBase + l = robot link l (host/sim/render_world.h, object_mask_id /
// decal_mask_id / robot_mask_id). Evaluation counts decals as scene items like objects: appearance
// alone cannot tell the sheet is not an object (issue 5). Only evaluation reads the masks: no
// segmentation method may.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace slamm::discovery {

using MaskVideo = std::vector<cv::Mat_<std::uint16_t>>;

inline constexpr std::uint16_t kDecalMaskBase = 500;
inline constexpr std::uint16_t kRobotMaskBase = 1000;

// A scene item the evaluation counts: an object (1..N) or a decal (kDecalMaskBase + d).
inline bool is_object_id(std::uint16_t id) noexcept { return id >= 1 && id < kRobotMaskBase; }
inline bool is_decal_id(std::uint16_t id) noexcept { return id >= kDecalMaskBase && id < kRobotMaskBase; }
inline bool is_robot_id(std::uint16_t id) noexcept { return id >= kRobotMaskBase; }

}  // namespace slamm::discovery
