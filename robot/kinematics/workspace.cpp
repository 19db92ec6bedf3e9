#include "robot/kinematics/workspace.h"

#include <algorithm>
#include <limits>

namespace slamm::robot {

double Workspace::clearance(const Eigen::Vector3d& p) const {
  if (!bounded()) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d to_min = p - box.min(), to_max = box.max() - p;
  return std::min({to_min.minCoeff(), to_max.minCoeff(), p.z() - floor()});
}

}  // namespace slamm::robot
