#include "robot/sim/probe_motion.h"

#include <cmath>
#include <stdexcept>

namespace slamm::sim {

int move_probe_to(PhysicsWorld& world, const Eigen::Vector3d& to, double speed) {
  if (!(speed > 0)) throw std::invalid_argument("probe speed must be positive");
  const Eigen::Vector3d from = world.probe_position();
  const double per_step = speed * world.timestep();
  const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / per_step)));
  for (int k = 1; k <= steps; ++k) {
    world.set_probe_position(from + (to - from) * (static_cast<double>(k) / steps));
    world.step();
  }
  return steps;
}

int poke(PhysicsWorld& world, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
         double speed) {
  world.set_probe_position(start);
  world.step();
  int steps = 1 + move_probe_to(world, end, speed);
  steps += move_probe_to(world, start, speed);
  world.park_probe();
  world.step();
  return steps + 1;
}

}  // namespace slamm::sim
