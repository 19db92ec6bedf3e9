// Pokes with Baxter's arm in the simulated world (DESIGN.md section 5, Robot: "start a few cm
// before the object opposite the push direction at about half its height, end a few cm past
// its centre"): the arm closes its gripper, comes down beside the object, pushes the fingers
// along a straight line through it, backs out and rises. The poked object moves, nothing else
// does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "robot/hardware/sim_robot.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"
#include "tests/robot/support/arm_motion.h"

namespace slamm::test {
namespace {

using hardware::GripperAction;
using hardware::JointTrajectory;
using hardware::SimRobot;

double extent_along(const sim::SceneObject& o, const Eigen::Vector3d& u) {
  double hi = -1e9;
  for (const sim::Part& p : o.parts) {
    hi = std::max(hi, sim::support_point(p.shape, o.T_world_object * p.T_object_part, u).dot(u));
  }
  return hi;
}

// Pushing away from Baxter (+x) through the centre: the endpoint starts 5.5 cm before the
// object's near side (the closed fingers reach 2.25 cm ahead of the endpoint at yaw pi/2, a
// little more at the other yaws tried) at half the object's height, and ends 2 cm past its
// centre. Half the height matters: at 3 cm the gripper base, 9.35 cm above the fingertips,
// hit the green android's head.
struct PokeLine {
  Eigen::Vector3d start, end;
};
PokeLine poke_line(const sim::Scene& scene, const sim::SceneObject& o) {
  const Eigen::Vector3d c = o.T_world_object.translation();
  const double near_x = -extent_along(o, -Eigen::Vector3d::UnitX());
  const double top = extent_along(o, Eigen::Vector3d::UnitZ());
  const double z = (scene.table.height + top) / 2;
  return {{near_x - 0.055, c.y(), z}, {c.x() + 0.02, c.y(), z}};
}

// The joint trajectory of one poke for the arm on the object's side, or nullopt if IK cannot
// follow the lines at any of the gripper yaws tried.
std::optional<JointTrajectory> poke_trajectory(const SimRobot& robot, Side side,
                                               const JointVector& q_now, const PokeLine& line) {
  const robot::ArmModel& arm = robot.model().arm(side);
  const sim::Pose& T_wb = robot.world().T_world_base();
  const Eigen::Vector3d lift(0, 0, 0.15);
  // Yaw pi/2 puts the closed fingers one behind the other, so the object meets one finger's
  // face; at yaw 0 it meets both and the 18 mm slot between them, which caught the yellow
  // figure's 24 mm goggles and carried the figure away with the gripper.
  constexpr double kQuarter = std::numbers::pi / 2;
  for (const auto& [yaw, tilt] : {std::pair{kQuarter, 0.0},
                                  {kQuarter - 0.5, 0.0},
                                  {kQuarter + 0.5, 0.0},
                                  {kQuarter, 0.4},
                                  {kQuarter - 0.5, 0.4},
                                  {kQuarter + 0.5, 0.4}}) {
    const auto pose = [&](const Eigen::Vector3d& p) { return gripper_down(p, yaw, tilt); };
    const auto q_above = solve(arm, T_wb, pose(line.start + lift), q_now);
    if (!q_above) continue;
    const auto down = cartesian_line(arm, T_wb, *q_above, pose(line.start));
    if (!down) continue;
    const auto push = cartesian_line(arm, T_wb, down->back(), pose(line.end));
    if (!push) continue;
    const auto back = cartesian_line(arm, T_wb, push->back(), pose(line.start));
    if (!back) continue;
    const auto up = cartesian_line(arm, T_wb, back->back(), pose(line.start + lift));
    if (!up) continue;
    JointTrajectory t;
    auto& w = t.arm(side);
    append_smooth(w, arm, q_now, joint_line(q_now, *q_above), 0, 0.3);
    append_smooth(w, arm, w.back().q, *down, 0.1);
    append_smooth(w, arm, w.back().q, *push, 0.1);
    append_smooth(w, arm, w.back().q, *back, 0.1);
    append_smooth(w, arm, w.back().q, *up, 0.1);
    std::printf(
        "poke with the %s arm, gripper yaw %.1f rad, tilt %.1f rad: %zu waypoints, "
        "%.1f s\n",
        robot::to_string(side), yaw, tilt, w.size(), t.duration());
    return t;
  }
  return std::nullopt;
}

class ArmPokeEachObject : public testing::TestWithParam<std::size_t> {};

TEST_P(ArmPokeEachObject, MovesTheTargetAndNothingElse) {
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  const std::size_t target = GetParam();
  const sim::SceneObject& object = scene.objects[target];
  const Side side = object.T_world_object.translation().y() >= 0 ? Side::left : Side::right;

  ASSERT_TRUE(robot.gripper(side, GripperAction::close).ok());
  ASSERT_TRUE(robot.wait(3.0).ok());
  const auto before = robot.world().object_poses();
  const hardware::JointState now = robot.joint_state();
  const auto trajectory =
      poke_trajectory(robot, side, side == Side::left ? now.position.left : now.position.right,
                      poke_line(scene, object));
  ASSERT_TRUE(trajectory.has_value()) << "no IK solution along the poke";
  const hardware::CommandResult result = run(robot, *trajectory);
  ASSERT_TRUE(result.ok()) << to_string(result.error) << ": " << result.detail;
  robot.advance(1.0);  // let everything come to rest
  for (std::size_t i = 0; i < robot.world().object_count(); ++i) {
    const double moved =
        (robot.world().object_pose(i).translation() - before[i].translation()).norm();
    std::printf("[ measure  ] arm poke %-15s: %-15s moved %8.2f mm\n", object.name.c_str(),
                robot.world().object_name(i).c_str(), moved * 1e3);
    if (i == target) {
      EXPECT_GE(moved, 0.02) << robot.world().object_name(i);
      const Eigen::Vector3d d =
          robot.world().object_pose(i).translation() - before[i].translation();
      const double turned =
          Eigen::AngleAxisd(before[i].linear().transpose() * robot.world().object_pose(i).linear())
              .angle();
      std::printf("[ measure  ] pushed %.1f mm along x, %.2f mm sideways, turned %.3f rad\n",
                  d.x() * 1e3, d.y() * 1e3, turned);
      // A push through the centre of a round object goes straight (the two boxes stand
      // turned, so their corners deflect them).
      if (object.name == "yellow_button" || object.name == "green_android" ||
          object.name == "yellow_figure") {
        EXPECT_LT(std::abs(d.y()), 1e-3) << object.name;
      }
    } else {
      EXPECT_LT(moved, 0.002) << robot.world().object_name(i);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(DefaultScene, ArmPokeEachObject, testing::Range<std::size_t>(0, 6),
                         [](const testing::TestParamInfo<std::size_t>& param) {
                           return sim::default_scene().objects[param.param].name;
                         });

}  // namespace
}  // namespace slamm::test
