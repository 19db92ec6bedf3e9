// The simulated Baxter: a RobotInterface backend driving the MuJoCo world. Every physics step
// the running command (sim_motions.h) interpolates its trajectory or ramp into servo targets,
// then the world steps. Time is simulated: it advances only through step()/advance() or
// wait(), so a renderer can take a camera frame between steps and runs are reproducible bit
// for bit.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "robot/hardware/robot_interface.h"
#include "robot/hardware/sim_motions.h"
#include "robot/sim/physics_world.h"
#include "robot/sim/scene.h"
#include "robot/sim/world_state.h"

namespace slamm::hardware {

struct SimRobotOptions {
  sim::PhysicsOptions physics;
  SimMotionSettings motion;
  std::optional<robot::RobotState> initial;  // default: sim::neutral_robot_state()
  std::optional<SafetyLimits> safety;        // default: scene_safety_limits(scene)
};

class SimRobot final : public RobotInterface {
 public:
  explicit SimRobot(const sim::Scene& scene, const SimRobotOptions& options = {});

  // Advances the simulation (and the running command) by whole physics steps; advance()
  // rounds `seconds` to the nearest number of steps. If the physics diverges (a non-finite
  // state) these throw std::runtime_error, the running command ends as backend_failure, and
  // every later command is refused the same way; wait() reports it as that result instead.
  void step(int steps = 1);
  void advance(double seconds);
  double time() const { return world_.time(); }

  // For the renderer, the pipeline's ground truth and tests.
  const sim::PhysicsWorld& world() const { return world_; }
  sim::WorldState world_state() const { return world_.state(); }

 protected:
  JointState read_joint_state() override;
  CommandResult start_trajectory(const JointTrajectory& trajectory) override;
  CommandResult start_gripper(Side side, GripperAction action) override;
  CommandResult start_head_pan(double angle) override;
  CommandStatus command_status() override { return status_; }
  CommandResult wait_for_command(double timeout_s) override;
  void halt() override;

 private:
  void begin(std::unique_ptr<SimMotion> motion);
  void finish(CommandResult result);
  // A failure to return instead of starting a command, once the physics has diverged.
  std::optional<CommandResult> refuse_if_diverged() const;

  sim::PhysicsWorld world_;
  SimMotionSettings settings_;
  sim::RobotTargets targets_;
  std::unique_ptr<SimMotion> motion_;  // the running command, if any
  double started_at_ = 0;
  CommandStatus status_;
  std::string diverged_;  // MuJoCo's complaint, once the simulation has diverged
};

}  // namespace slamm::hardware
