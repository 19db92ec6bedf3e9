// A grasp that loses its object, on the simulated robot through the run's CommandQueue (the
// queue `slamm run` drives, planner and MuJoCo physics included): a yellow figure made heavy
// and slippery (2.5 kg, friction 0.1: the fingers' grip cannot carry its weight) slides out of
// the fingers as the arm lifts it. The queue must tell (dropped() says how), stop the arm
// where it is rather than turn an empty gripper in front of the camera, drop the rest of the
// plan and open the gripper. The figure as it is must be held to the end of its views with
// nothing reported: the check must not fire on a good grip. A grasp that puts the figure back
// (GraspRequest::put_back) holds it while carried, lets go of it on the table and reports no drop.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "host/pipeline/command_queue.h"
#include "robot/hardware/sim_robot.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene_parser.h"

namespace slamm {
namespace {

struct GraspRun {
  std::optional<std::string> dropped;
  std::optional<std::string> execution_failure;
  std::vector<nlohmann::json> log;
  double lifted_m = 0;    // how far the figure rose above where it stood, at most
  double final_m = 0;     // and at the end
  double opening_m = 0;   // the fingers' position at the end (0 = closed)
  double arm_speed = 0;   // rad/s, the fastest joint of the grasping arm at the end
  bool plan_failed = false;
  int held_frames = 0;    // frames the queue said an arm holds the figure
  bool held_at_end = false;
  double moved_m = 0;     // how far the figure ended from where it stood
};

// Grasps the yellow figure of `scene` from the neutral pose, as the run's queue does, and runs
// the robot until the queue is idle (at most 60 s of simulated time).
GraspRun grasp_figure(const sim::Scene& scene, const planning::GraspRequest& request = {}) {
  hardware::SimRobot robot(scene);
  robot.advance(0.2);  // the objects settle where physics holds them
  const std::size_t figure = *robot.world().find_object("yellow_figure");
  const Eigen::Vector3d p0 = robot.world().object_pose(figure).translation();
  const double z0 = p0.z();
  sim::Scene now = scene;
  std::vector<planning::ObjectEstimate> others;
  planning::ObjectEstimate target;
  for (std::size_t i = 0; i < now.objects.size(); ++i) {
    now.objects[i].T_world_object = robot.world().object_pose(i);
    (i == figure ? target : others.emplace_back()) = planning::estimate_from_object(now.objects[i]);
  }
  planning::PlannerOptions options;
  options.joint.time_limit_s = 5.0;  // the dev preset's sanitizers slow collision checks ~100x
  CommandQueue queue(robot, now, options);
  queue.plan_perceived(target, others, {.allow_grasp = true, .grasp_only = true, .grasp = request});
  GraspRun run;
  for (int frame = 0; frame < 1200; ++frame) {
    queue.drive(frame);
    if (queue.idle()) break;
    robot.advance(0.05);
    queue.check_finished(frame);
    run.held_frames += queue.holding().has_value();
    run.lifted_m = std::max(run.lifted_m, robot.world().object_pose(figure).translation().z() - z0);
  }
  robot.advance(0.5);
  run.plan_failed = queue.last_plan_failure().has_value();
  run.dropped = queue.dropped();
  run.execution_failure = queue.last_execution_failure();
  run.log = queue.log();
  run.final_m = robot.world().object_pose(figure).translation().z() - z0;
  run.moved_m = (robot.world().object_pose(figure).translation() - p0).norm();
  run.held_at_end = queue.holding().has_value();
  const hardware::JointState js = robot.joint_state();
  run.opening_m = js.position.gripper[0] + js.position.gripper[1];
  for (const auto* v : {&js.velocity.left, &js.velocity.right}) run.arm_speed = std::max(run.arm_speed, v->cwiseAbs().maxCoeff());
  for (const auto& e : run.log) std::printf("  %s\n", e.dump().c_str());
  return run;
}

bool logged(const std::vector<nlohmann::json>& log, const std::string& command, const std::string& result_prefix) {
  for (const auto& e : log) {
    if (e["command"] == command && e["result"].get<std::string>().rfind(result_prefix, 0) == 0) return true;
  }
  return false;
}

TEST(GraspDrop, AnObjectTooHeavyForTheGripSlipsOutAndTheArmStopsAndLetsGo) {
  planning::quiet_ompl_logging();
  sim::Scene scene = sim::default_scene();
  for (sim::SceneObject& o : scene.objects) {
    if (o.name == "yellow_figure") o.mass = 2.5, o.friction = 0.1;
  }
  const GraspRun run = grasp_figure(scene);
  ASSERT_FALSE(run.plan_failed);
  ASSERT_TRUE(run.dropped.has_value()) << "the queue did not notice; the figure rose at most " << run.lifted_m * 1e3 << " mm";
  std::printf("[ measure  ] dropped: %s; the figure rose at most %.1f mm, ends %.1f mm above its start\n",
              run.dropped->c_str(), run.lifted_m * 1e3, run.final_m * 1e3);
  EXPECT_LT(run.final_m, 0.03) << "it is back on the table (or below it)";
  EXPECT_TRUE(logged(run.log, "gripper open (release)", "done"));
  EXPECT_FALSE(logged(run.log, "gripper open (release)", "refused"));
  EXPECT_GT(run.opening_m, 0.01) << "the gripper let go";
  EXPECT_LT(run.arm_speed, 0.05) << "the arm stopped";
  // After the drop nothing of the plan ran on: the only command that ends well is the release.
  bool after = false;
  for (const auto& e : run.log) {
    const std::string result = e["result"];
    if (after && result == "done") {
      EXPECT_EQ(e["command"], "gripper open (release)") << e.dump();
    }
    after = after || result.rfind("dropped", 0) == 0;
  }
}

TEST(GraspDrop, TheFigureIsHeldToTheEndOfItsViewsWithNothingReported) {
  planning::quiet_ompl_logging();
  const GraspRun run = grasp_figure(sim::default_scene());
  ASSERT_FALSE(run.plan_failed);
  EXPECT_FALSE(run.dropped.has_value()) << *run.dropped;
  EXPECT_FALSE(run.execution_failure.has_value()) << *run.execution_failure;
  EXPECT_GT(run.lifted_m, 0.10);
  EXPECT_GT(run.final_m, 0.10) << "still held up in front of the camera";
  for (const auto& e : run.log) {
    EXPECT_EQ(e["result"].get<std::string>().find("failed"), std::string::npos) << e.dump();
  }
}

TEST(GraspDrop, AFigurePutBackIsLetGoOfOnTheTableWithNoDropReported) {
  planning::quiet_ompl_logging();
  const GraspRun run = grasp_figure(sim::default_scene(), {.put_back = true});
  ASSERT_FALSE(run.plan_failed);
  EXPECT_FALSE(run.dropped.has_value()) << *run.dropped;
  EXPECT_FALSE(run.execution_failure.has_value()) << *run.execution_failure;
  std::printf("[ measure  ] held for %d frames, lifted %.1f mm, put back %.1f mm from where it stood\n", run.held_frames,
              run.lifted_m * 1e3, run.moved_m * 1e3);
  EXPECT_GT(run.lifted_m, 0.10);
  EXPECT_GT(run.held_frames, 500) << "the queue did not say it held the figure through its views";
  EXPECT_FALSE(run.held_at_end);
  EXPECT_LT(run.moved_m, 0.01);
  EXPECT_GT(run.opening_m, 0.01) << "the gripper let go";
  EXPECT_TRUE(logged(run.log, "gripper open (put back)", "done"));
}

}  // namespace
}  // namespace slamm
