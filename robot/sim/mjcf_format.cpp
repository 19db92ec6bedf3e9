#include "robot/sim/mjcf_format.h"

#include <fmt/format.h>

namespace slamm::sim::mjcf {

std::string vec(const Eigen::Vector3d& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }

std::string placement(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return fmt::format("pos=\"{}\" quat=\"{} {} {} {}\"", vec(T.translation()), q.w(), q.x(), q.y(),
                     q.z());
}

std::string friction(double sliding) {
  return fmt::format("friction=\"{} 0.005 0.0001\"", sliding);
}

}  // namespace slamm::sim::mjcf
