// Number and attribute formatting shared by the MJCF writers (scene and robot). fmt's "{}"
// prints the shortest text that reads back to the same double: the model gets exactly the
// description's numbers.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/sim/scene.h"

namespace slamm::sim::mjcf {

std::string vec(const Eigen::Vector3d& v);
// pos="x y z" quat="w x y z" of a rigid transform.
std::string placement(const Pose& T);
// Sliding friction; torsional and rolling (ignored by condim 3) stay at MuJoCo's defaults.
std::string friction(double sliding);

}  // namespace slamm::sim::mjcf
