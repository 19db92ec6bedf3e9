// Collision checking of one arm's configurations for one stage of a plan: the arm's link
// shapes (posed by forward kinematics) against the environment (table, floor, objects, the
// target) and against the rest of the robot (the other arm, torso, head) and its own
// non-adjacent links; optionally a carried object that moves with the hand. The rest of the
// robot stays as in the state given at construction. What may touch what is the stage's rule:
// the target may touch the fingers only at the contact stages (grasp line, poke), a carried
// object may touch the table only while it is lifted off it. A checker is not thread-safe
// (it keeps scratch space); make one per thread.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/planning/convex.h"
#include "robot/planning/planning_scene.h"
#include "robot/planning/robot_collision_model.h"

namespace slamm::planning {

using robot::JointVector;

struct StageRules {
  // Every checked pair must be more than this far apart (touching counts as contact).
  double margin = 0.01;        // to the environment (m)
  double self_margin = 0.005;  // between the robot's own links, and the carried object (m)
  double gripper = 0;          // finger joint position of the planning arm (m)
  bool fingers_may_touch_target = false;
  // A carried object, in the frame of the arm's last joint link: it moves rigidly with the
  // hand (the fingers and hand are not checked against it).
  std::vector<Convex> carried;
  bool carried_may_touch_table = false;
  // The endpoint keeps this far inside the faces of the scene's workspace box: the hardware
  // interface checks the interpolated trajectory, which strays a little from the checked
  // states. Not from its floor: pokes and grasps skim the table, and the table's own margin
  // already keeps the fingers (and with them the endpoint) above it.
  double workspace_margin = 0.01;
  // Motion checks: states no farther apart than this (any point of the arm or carried object,
  // and any joint). With a margin m and a step s every in-between state keeps m - s/2.
  double step_m = 0.01;
  double step_rad = std::numbers::pi / 180;
};

struct Contact {
  std::string a, b;  // the arm's link (or "carried object") and what it is too close to
  double distance = 0;
};

class CollisionChecker {
 public:
  // `target` (base frame; may be null) is the object to be manipulated. `state` gives the
  // other arm, the head and the other gripper; its entries for `arm` are ignored. Keeps
  // references to `robot` (and through it the RobotModel): both must outlive the checker.
  CollisionChecker(const RobotCollisionModel& robot, const PlanningScene& scene,
                   const Obstacle* target, robot::Side arm, const robot::RobotState& state,
                   StageRules rules);

  robot::Side arm() const noexcept { return arm_; }
  const StageRules& rules() const noexcept { return rules_; }
  const robot::ArmModel& arm_model() const;

  // True when the configuration is within limits, the endpoint within the workspace and
  // every checked pair keeps its margin.
  bool valid(const JointVector& q) const;
  // The first pair found closer than its margin (none: valid); outside the limits reports
  // the joint, outside the workspace the "endpoint" and the "workspace".
  std::optional<Contact> first_contact(const JointVector& q) const;
  // The smallest gap minus margin over every checked pair (negative: in contact), and the
  // pair; the workspace is not a pair (see workspace_clearance).
  Contact worst_pair(const JointVector& q) const;
  // How far the endpoint is inside the workspace (its faces moved in by the margin; negative:
  // outside). +infinity for a scene without one.
  double workspace_clearance(const JointVector& q) const;

  // An upper bound on how far any point of the moving geometry travels between a and b on
  // the straight joint-space line.
  double point_travel_bound(const JointVector& a, const JointVector& b) const;
  // Number of equal steps that keep every step within rules().step_m and step_rad.
  int motion_steps(const JointVector& a, const JointVector& b) const;
  // Every state on the straight line a -> b, excluding a, at motion_steps() resolution.
  bool motion_valid(const JointVector& a, const JointVector& b) const;

 private:
  enum class Role { link, finger, carried };
  struct Moving {
    Convex local;  // in the frame of its anchor link
    int anchor = 0;
    int geometry = -1;  // index into RobotCollisionModel::links() (-1: carried object)
    Role role = Role::link;
    std::string name;
  };
  struct Placed {
    Convex shape;
    Aabb box;
    std::string name;
    int geometry = -1;  // robot link (fixed part of the robot), else -1
    bool target = false, table = false;
  };
  // Scans the pairs; stops at the first contact when `worst` is null.
  bool scan(const JointVector& q, Contact* first, Contact* worst) const;
  bool environment_skipped(const Moving& m, const Placed& e) const;

  const RobotCollisionModel& robot_;
  robot::Side arm_;
  StageRules rules_;
  std::vector<Moving> moving_;
  std::vector<Placed> environment_;
  std::vector<Placed> fixed_robot_;
  std::vector<std::vector<int>> fixed_pairs_;   // per fixed robot shape: moving shapes checked
  std::vector<std::array<int, 2>> self_pairs_;  // moving x moving pairs that are checked
  robot::Workspace workspace_;                  // the scene's, faces moved in by the margin
  JointVector lever_;  // per joint: bound on the distance of any moving point from its axis
  // Scratch for scan(), kept to avoid allocating per check: a checker is used by one thread.
  mutable std::vector<Convex> posed_;
  mutable std::vector<Aabb> boxes_;
};

}  // namespace slamm::planning
