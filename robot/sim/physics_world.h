// The simulated table-top world: MuJoCo physics built from a Scene and the robot description.
// One fixed timestep; the same scene and the same sequence of commands give bit-identical
// trajectories (MuJoCo is deterministic and nothing here draws random numbers - the scene's
// seed is for the camera).
//
// The robot's joints are position-servoed (robot_mjcf.h) with gravity compensation and
// velocity feed-forward applied every step (robot_joints.h). This class knows targets, not
// trajectories: the simulated robot backend (robot/hardware/sim_robot.h) interpolates those.
// Move-only; one world per scene instance.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/kinematics/robot_model.h"
#include "robot/sim/mjcf_writer.h"
#include "robot/sim/robot_joints.h"
#include "robot/sim/scene.h"
#include "robot/sim/world_state.h"

namespace slamm::sim {

class PhysicsWorld {
 public:
  // Throws std::runtime_error when MuJoCo rejects the generated model (a bug, not bad input:
  // scenes and descriptions are validated when parsed). The robot starts at
  // neutral_robot_state(), holding still; the default robot is the embedded Baxter.
  PhysicsWorld(const Scene& scene, robot::RobotModel robot, const PhysicsOptions& options = {});
  explicit PhysicsWorld(const Scene& scene, const PhysicsOptions& options = {});

  // Advances by `steps` fixed timesteps. Throws std::runtime_error if the simulation diverges
  // (MuJoCo flags a non-finite state) instead of silently resetting it as MuJoCo would.
  void step(int steps = 1);
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Objects, in the scene's order.
  std::size_t object_count() const { return objects_.size(); }
  const std::string& object_name(std::size_t i) const { return objects_.at(i).name; }
  std::optional<std::size_t> find_object(std::string_view name) const;
  Pose object_pose(std::size_t i) const;  // T_world_object now
  std::vector<Pose> object_poses() const;

  // The robot. Joint states are read from qpos/qvel, so they describe the state after the last
  // step (MuJoCo's xpos/xquat still describe the state before it).
  const robot::RobotModel& robot() const { return robot_; }
  const Pose& T_world_base() const { return T_world_base_; }
  robot::RobotState robot_positions() const { return joints_.positions(*data_); }
  robot::RobotState robot_velocities() const { return joints_.velocities(*data_); }
  // Servo targets from the next step on; they stay until replaced.
  void set_robot_targets(const RobotTargets& targets);
  const RobotTargets& robot_targets() const { return targets_; }
  // Puts the robot at `q`, at rest, with the targets there too. For setting up a world (and
  // the kinematic tests), not for moving the robot during a run: it teleports.
  void place_robot(const robot::RobotState& q);
  // T_world_link of every description link at the current joint positions.
  std::vector<Pose> robot_link_poses() const;

  WorldState state() const;

  const PhysicsOptions& options() const { return options_; }
  // For tests and the backends: the underlying MuJoCo model and state.
  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  const std::string& mjcf() const { return mjcf_; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  struct ObjectSlot {
    std::string name;
    int qpos_address = 0;  // free joint: x y z, then quaternion w x y z
  };

  PhysicsOptions options_;
  robot::RobotModel robot_;
  Pose T_world_base_;
  std::string mjcf_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::vector<ObjectSlot> objects_;
  RobotJoints joints_;
  RobotTargets targets_;
};

}  // namespace slamm::sim
