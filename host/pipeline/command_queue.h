// The robot's to-do list during a run, for any backend of the hardware interface (the simulated
// robot in-process, or a Baxter over ROS - the same queue drives both): head turns, gripper
// actions, trajectories, and manipulation plans, which are planned only when they start - from
// the joints the robot measures then, among the obstacles known then - and expand into the
// commands they consist of. Commands run one at a time; a command that is refused or fails
// drops the rest of its plan. A grasp whose fingers close on nothing, or whose object slips
// out while it is carried, is dropped too: the arm stops where it is and the gripper opens.
// Every command and how it ended is logged (robot.json's `commands`).
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "robot/hardware/robot_interface.h"
#include "robot/planning/manipulation_planner.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene.h"

namespace slamm {

class CommandQueue {
 public:
  // `workspace`: where the robot stands and the table (the scene's torso pose and table); it
  // places the head camera for planning. Both references must outlive the queue.
  CommandQueue(hardware::RobotInterface& robot, const sim::Scene& workspace, planning::PlannerOptions planner = {});

  // What a plan is made for, decided when it starts.
  struct PlanTarget {
    planning::PlanningScene scene;     // the table and the obstacles
    planning::ObjectEstimate target;
  };
  struct PlanRequestOptions {
    bool allow_grasp = false;  // a grasp when one fits, else a poke ...
    bool grasp_only = false;   // ... or a failure
    planning::GraspRequest grasp;
    // A failed plan: recorded (last_plan_failure) and the queue goes on; false: it throws.
    bool failure_is_result = true;
  };
  void plan(std::string label, std::function<PlanTarget()> target, PlanRequestOptions options);
  // A perceived object among the other perceived ones and the workspace's table.
  void plan_perceived(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                      PlanRequestOptions options);
  void head(double angle);

  // Starts queued commands while the robot is idle (plans expand first). `frame`: for the log.
  void drive(int frame);
  // After the robot moved on: watches the grip of a grasp, logs a command that ended, and drops
  // the rest of its plan when it ended badly. Returns that command's result (nullopt: none
  // ended; a grasp that lost its object ends its command as `stopped`).
  std::optional<hardware::CommandResult> check_finished(int frame);

  // Nothing queued and nothing running.
  bool idle() { return queue_.empty() && !robot_.poll().running(); }
  // Why the latest plan failed; empty after one that succeeded.
  const std::optional<std::string>& last_plan_failure() const { return last_plan_failure_; }
  // How the latest plan's execution ended early: a command the robot refused or that failed
  // (e.g. an arm that fell behind its trajectory); empty while it runs and after it succeeded.
  const std::optional<std::string>& last_execution_failure() const { return last_execution_failure_; }
  // How the latest grasp lost its object (the fingers closed on nothing, or it slipped out);
  // empty while it holds, and after a plan that was not a grasp.
  const std::optional<std::string>& dropped() const { return dropped_; }
  // The arm whose fingers hold the grasped object while it moves (a trajectory after the
  // grasp's close is running and nothing was dropped); nullopt otherwise.
  std::optional<robot::Side> holding() const {
    if (running_label_.empty() || !running_holds_ || running_kind_ != Step::Kind::trajectory) return std::nullopt;
    return running_side_;
  }
  const std::vector<nlohmann::json>& log() const { return log_; }

 private:
  struct Step {
    enum class Kind { head, gripper, trajectory, plan };
    Kind kind = Kind::head;
    double angle = 0;
    robot::Side side = robot::Side::left;
    hardware::GripperAction grip = hardware::GripperAction::close;
    hardware::JointTrajectory trajectory;
    std::function<PlanTarget()> target;
    PlanRequestOptions plan;
    int group = -1;  // the plan this step came from (a failure drops the rest of it)
    std::string label;
    bool holds_object = false;  // planning::PlanCommand::holds_object
  };

  // With the object held the fingers stay apart by its width; this close to the closed end of
  // their stroke nothing is between them (every object a grasp is planned for is wider).
  static constexpr double kEmptyGripM = 0.002;

  void record(int frame, const std::string& label, const std::string& result);
  void expand_plan(int frame, const Step& s);
  void fail_group(int group);
  // The fingers of a grasp that should hold its object are (nearly) closed: stops the arm,
  // drops the rest of the plan and queues the gripper's release.
  void watch_grip(int frame, hardware::CommandStatus& status);

  hardware::RobotInterface& robot_;
  const sim::Scene& workspace_;
  planning::ManipulationPlanner planner_;
  std::deque<Step> queue_;
  std::optional<std::string> last_plan_failure_;
  std::optional<std::string> dropped_;
  std::optional<std::string> last_execution_failure_;
  std::string running_label_;
  int running_group_ = -1;
  Step::Kind running_kind_ = Step::Kind::head;
  robot::Side running_side_ = robot::Side::left;
  bool running_holds_ = false;
  bool release_pending_ = false;
  int next_group_ = 0;
  std::vector<nlohmann::json> log_;
};

}  // namespace slamm
