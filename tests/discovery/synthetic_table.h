// A ray-cast table-top for discovery tests, with its labels known by construction: a table top
// (z = 0, 1 m square) with a box standing on it and a flat patch lying on it, and the floor
// 0.75 m below with a patch of its own. Labels are the ideal segmentation: 1 table, 2 box,
// 3 floor, 4 floor patch, 5 table patch.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "host/discovery/video_segmentation.h"

namespace slamm::test {

inline constexpr int kWidth = 320, kHeight = 240;
inline constexpr int kTable = 1, kBox = 2, kFloor = 3, kFloorPatch = 4, kTablePatch = 5;

// The box: x in [-0.05, 0.05], y in [-0.04, 0.04], z in [0, 0.08].
inline const Eigen::Vector3d kBoxMin(-0.05, -0.04, 0.0), kBoxMax(0.05, 0.04, 0.08);

struct SyntheticTable {
  discovery::DiscoveryVideo video;
  discovery::LabelVideo labels;  // the ideal segmentation, one id per surface over all frames
};

// One frame per camera centre, each looking at the box from 0.8 m above the table; depth gets
// Gaussian noise of `noise_m` drawn from rng. kWidth x kHeight, fx = 262.5 (a Kinect at half size).
SyntheticTable synthetic_table(const std::vector<Eigen::Vector3d>& camera_centres, double noise_m, std::mt19937& rng);

}  // namespace slamm::test
