// The robot's collision geometry for planning: each link's shapes from the description as
// convex primitives, which arm (if any) moves the link and which of its seven joint links it
// is rigidly attached to, and the self-collision pairs worth checking. A pair is skipped when
// the links are adjacent in the tree (after collapsing links that have no shapes: their
// capsules overlap at the joint by design) or when they already overlap at the neutral pose
// (shapes that always touch, e.g. the torso box and the shoulder), MoveIt's "allowed
// collision matrix" in its simplest form.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"
#include "robot/planning/convex.h"

namespace slamm::planning {

struct LinkGeometry {
  std::size_t link = 0;  // index into the description's links
  std::string name;
  std::vector<Convex> shapes;      // in the link's frame
  std::optional<robot::Side> arm;  // the arm whose joints move it (none: torso, head, ...)
  int anchor = -1;                 // arm joint (0..6) whose child link carries it rigidly
  bool finger = false;             // a gripper finger: may touch the target at contact stages
};

class RobotCollisionModel {
 public:
  explicit RobotCollisionModel(const robot::RobotModel& model);

  const robot::RobotModel& model() const noexcept { return model_; }
  const std::vector<LinkGeometry>& links() const noexcept { return links_; }
  // Whether the self-collision pair (indices into links()) is checked.
  bool pair_checked(std::size_t a, std::size_t b) const { return checked_[a * links_.size() + b]; }
  // The pairs dropped because they overlap at the neutral pose (for reports).
  const std::vector<std::pair<std::string, std::string>>& touching_at_neutral() const noexcept {
    return touching_at_neutral_;
  }
  // Every link's shapes posed at `state` (base frame), indexed as links().
  std::vector<std::vector<Convex>> posed(const robot::RobotState& state) const;

 private:
  const robot::RobotModel& model_;
  std::vector<LinkGeometry> links_;
  std::vector<bool> checked_;
  std::vector<std::pair<std::string, std::string>> touching_at_neutral_;
};

// The gripper's finger joint position (m) for a gap `width` between the fingers, clamped to
// the stroke.
double finger_position_for_width(const robot::RobotModel& model, robot::Side side, double width);

}  // namespace slamm::planning
