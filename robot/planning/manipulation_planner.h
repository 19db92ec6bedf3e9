// Manipulation planning (paper section III-B), the entry point: given an object's pose and
// extents, the scene and the robot's current state, a timed plan for one arm - a grasp
// (transit to the pre-grasp, straight approach, close, lift, carry in front of the head
// camera and turn it through views of all its sides; if asked, turn it upside down there where
// the arm can, and carry it back, put it down and let go) where the gripper fits the object and
// IK finds a collision-free grasp, else a poke (transit to the start beside the object,
// straight push through it, retreat) - or a typed failure. Nothing inside throws out of
// plan(): OMPL runs inside joint_space_planner, which turns its exceptions into statuses.
#pragma once

#include <cstdint>
#include <optional>

#include "robot/kinematics/robot_model.h"
#include "robot/planning/cartesian_line.h"
#include "robot/planning/joint_space_planner.h"
#include "robot/planning/plan.h"
#include "robot/planning/robot_collision_model.h"
#include "robot/planning/underside_view.h"
#include "robot/planning/view_trajectory.h"

namespace slamm::planning {

struct PlannerOptions {
  double transit_margin = 0.01;    // free-space motions keep this from the environment (m)
  double contact_margin = 0.004;   // the straight lines near the table and objects (m)
  double self_margin = 0.005;      // between the robot's own links (m)
  // The endpoint keeps this inside the faces of the scene's workspace box (StageRules).
  double workspace_margin = 0.01;
  double velocity_scale = 0.5;     // of each joint's velocity limit
  double acceleration_time = 0.5;  // s to reach the (scaled) velocity limit from rest
  double sample_dt = 0.01;         // s between timed waypoints (Baxter's trajectory rate: 100 Hz)
  double approach_speed = 0.08, poke_speed = 0.10, lift_speed = 0.08;  // tool speeds (m/s)
  double lift_height = 0.15, retreat_height = 0.10;  // m, straight up after grasp / poke
  double gripper_close_s = 1.0;
  int ik_seeds = 4;           // IK starts per candidate pose: current, neutral, then random
  int max_transit_plans = 4;  // RRT-Connect calls per plan() before giving up
  std::uint32_t seed = 1;     // IK restarts and random IK starts
  GraspOptions grasp;
  PokeOptions poke;
  ViewOptions view;
  UndersideOptions underside;
  LineOptions line;
  JointPlanOptions joint;
};

// What a grasp does beyond lifting the object and turning it in front of the camera.
struct GraspRequest {
  // After the views, carry the object back, set it down where it was taken, let go and retreat
  // to the pre-grasp: a second grasp can then hold it where these fingers hid it.
  bool put_back = false;
  // An earlier grasp's fingers closed along this direction (world frame, either sign): only
  // grasps whose closing axis is at least min_angle_deg from it are tried, so that what those
  // fingers covered is in view this time.
  std::optional<Eigen::Vector3d> closing_across;
  double min_angle_deg = 60;
  // After the spin, turn the object upside down in view (underside_view.h) where the arm can.
  // Off by default: it needs fingers whose pads resist torsion (in MuJoCo, finger_condim 4 of
  // sim::RobotPhysicsOptions; with point contacts the figure turns over and falls out), and
  // `slamm run` does not ask for it yet (see the README).
  bool show_underside = false;
};

struct PlanRequest {
  ObjectEstimate target;      // world frame: pose of the box centre, extents, kind if known
  robot::RobotState current;  // both arms, head, grippers
  // The head camera (optical axes), world frame; default: the model's RGB-D sensor
  // (robot::head_rgbd_pose, what the simulator renders from) at current.head_pan.
  std::optional<Eigen::Isometry3d> T_world_camera;
  bool allow_grasp = true;
  std::optional<robot::Side> arm;  // only this arm (default: the nearer first, then the other)
  GraspRequest grasp;
};

class ManipulationPlanner {
 public:
  // Keeps a reference to `model`: it must outlive the planner.
  explicit ManipulationPlanner(const robot::RobotModel& model, PlannerOptions options = {});

  // `scene` holds the table and the other objects (not the target).
  PlanOutcome plan(const PlanningScene& scene, const PlanRequest& request) const;

  const RobotCollisionModel& collision_model() const noexcept { return robot_; }
  const PlannerOptions& options() const noexcept { return options_; }
  TimingLimits timing_limits(robot::Side side) const;

 private:
  const robot::RobotModel& model_;
  RobotCollisionModel robot_;
  PlannerOptions options_;
};

}  // namespace slamm::planning
