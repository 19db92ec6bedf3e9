// A 4x4 camera-to-world matrix as frame folders hold it (frame-NNNNNN.pose.txt), for tests that
// compare against the simulator's ground truth.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

namespace slamm::test {

inline Eigen::Isometry3d read_pose_matrix(const std::filesystem::path& file) {
  std::ifstream in(file);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> m(r, c);
  return Eigen::Isometry3d(m);
}

}  // namespace slamm::test
