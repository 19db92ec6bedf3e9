#include "host/io/trajectory_io.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string>

#include "host/core/input_error.h"
#include "host/io/atomic_file.h"
#include "host/io/text_lines.h"

namespace slamm::io {

void write_tum_trajectory(const std::filesystem::path& path, std::span<const StampedPose> trajectory) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose& s : trajectory) {
    // + 0.0 turns -0 into 0, so that exact zeros read "0" rather than "-0".
    const Eigen::Vector3d t = s.pose.translation().array() + 0.0;
    const Eigen::Vector4d q = Eigen::Quaterniond(s.pose.linear()).coeffs().array() + 0.0;  // x y z w
    // Timestamps are fixed-point: TUM's are ~1.3e9 s, where 9 significant digits would round
    // away the 30 Hz frame spacing.
    fmt::format_to(std::back_inserter(text), "{:.6f} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n", s.timestamp,
                   t.x(), t.y(), t.z(), q[0], q[1], q[2], q[3]);
  }
  write_text_atomic(path, text);
}

std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& path) {
  std::vector<StampedPose> trajectory;
  for (const TextLine& line : read_text_lines(path)) {
    expect_fields(path, line, 8, "timestamp tx ty tz qx qy qz qw");
    double v[8];
    for (std::size_t f = 0; f < 8; ++f) v[f] = finite_field(path, line, f);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen takes w first
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      throw InputError(path,
                       fmt::format("line {}: quaternion has norm {:.6g}, not a unit quaternion", line.number, norm));
    }
    StampedPose s;
    s.timestamp = v[0];
    s.pose.linear() = q.normalized().toRotationMatrix();
    s.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    trajectory.push_back(s);
  }
  return trajectory;
}

}  // namespace slamm::io
