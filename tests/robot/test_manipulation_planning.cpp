// Manipulation planning on the default scene (paper section III-B): a plan for every object
// (a grasp where the gripper fits it, a poke otherwise), every state along every plan
// collision-free when re-checked at fine resolution, the timed trajectory within the joint
// limits and velocity limits, the grasped object in front of the camera for a whole
// recording, and typed failures for an unreachable object, bad input and a start in contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/planning/collision_checker.h"
#include "robot/planning/grasp_generator.h"
#include "robot/planning/gripper_geometry.h"
#include "robot/planning/joint_space_planner.h"
#include "robot/planning/manipulation_planner.h"
#include "robot/planning/poke_generator.h"
#include "robot/planning/target_box.h"
#include "robot/planning/time_parameterization.h"
#include "robot/planning/underside_view.h"
#include "robot/sim/scene_parser.h"

namespace slamm::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

robot::RobotState neutral_state() {
  robot::RobotState s;
  s.left = s.right = robot::baxter_neutral_configuration();
  return s;
}

JointVector arm_q(const robot::RobotState& s, robot::Side side) {
  return side == robot::Side::left ? s.left : s.right;
}

// Whether some horizontal extent of the object fits between the open fingers.
bool gripper_fits(const ObjectEstimate& e, const GripperGeometry& g, const GraspOptions& o) {
  const double narrow = std::min(e.extents.x(), e.extents.y());
  return narrow + 2 * o.finger_clearance <= g.open_width;
}

struct ScenePlan {
  std::string object;
  ObjectEstimate estimate;
  PlanningScene scene;
  std::optional<PlanOutcome> outcome;
  double ms = 0;
};

class DefaultScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    quiet_ompl_logging();
    seed_ompl(20240607);  // repeatable plans (unless a call runs into its time limit)
    model_ = new robot::RobotModel(robot::baxter_model());
    // The dev preset's sanitizers slow collision checks ~100x (1-2 us per state in release):
    // give RRT-Connect the time a release build would need a hundredth of, so that the plans
    // do not depend on the build type. Release plans take milliseconds either way.
    PlannerOptions options;
    options.joint.time_limit_s = 5.0;
    planner_ = new ManipulationPlanner(*model_, options);
    scene_ = new sim::Scene(sim::default_scene());
    plans_ = new std::vector<ScenePlan>();
    for (const sim::SceneObject& o : scene_->objects) {
      ScenePlan p{o.name, estimate_from_object(o), planning_scene_from(*scene_, o.name), {}, 0};
      PlanRequest r;
      r.target = p.estimate;
      r.current = neutral_state();
      r.T_world_camera = sim::camera_pose_in_world(*scene_, model_->head());
      r.grasp.show_underside = true;
      p.outcome = planner_->plan(p.scene, r);
      if (p.outcome->ok()) p.ms = p.outcome->plan().timings.total_ms;
      plans_->push_back(p);
      // The figure's grasp once more, put back after its views (and its underside): every test
      // checks it too.
      if (o.name == "yellow_figure") {
        r.grasp.put_back = true;
        p.object = o.name + " (put back)";
        p.outcome = planner_->plan(p.scene, r);
        if (p.outcome->ok()) p.ms = p.outcome->plan().timings.total_ms;
        plans_->push_back(std::move(p));
      }
    }
  }
  static void TearDownTestSuite() {
    delete plans_;
    delete scene_;
    delete planner_;
    delete model_;
  }
  static inline robot::RobotModel* model_ = nullptr;
  static inline ManipulationPlanner* planner_ = nullptr;
  static inline sim::Scene* scene_ = nullptr;
  static inline std::vector<ScenePlan>* plans_ = nullptr;
};

TEST_F(DefaultScene, EveryObjectGetsAPlanGraspWhereTheGripperFits) {
  const GripperGeometry g = gripper_geometry(planner_->collision_model(), robot::Side::left);
  double total_ms = 0;
  int grasps = 0;
  for (const ScenePlan& p : *plans_) {
    ASSERT_TRUE(p.outcome->ok()) << p.object << ": " << to_string(p.outcome->failure().reason)
                                 << ": " << p.outcome->failure().detail;
    const ManipulationPlan& plan = p.outcome->plan();
    std::printf(
        "[ measure  ] %-15s %-5s %-5s arm  %7.1f ms (IK+lines %6.1f, OMPL %6.1f in %d calls), "
        "%d candidates, %5.1f s of motion%s\n             (%s)\n",
        p.object.c_str(), to_string(plan.kind), robot::to_string(plan.arm), plan.timings.total_ms,
        plan.timings.ik_ms, plan.timings.ompl_ms, plan.timings.ompl_calls,
        plan.timings.candidates_tried, plan.duration(),
        plan.grasp ? (", " + plan.grasp->label).c_str() : "", plan.timings.search.c_str());
    total_ms += plan.timings.total_ms;
    const bool fits = gripper_fits(p.estimate, g, planner_->options().grasp);
    EXPECT_EQ(plan.kind == PlanKind::grasp, fits) << p.object;
    grasps += plan.kind == PlanKind::grasp;
  }
  std::printf("[ measure  ] %.1f ms per plan on average over %zu objects\n",
              total_ms / static_cast<double>(plans_->size()), plans_->size());
  // The paper's scene: one yellow figure to grasp (held, and put back), the rest to poke.
  EXPECT_EQ(grasps, 2);
}

// Re-checks every plan between its timed samples at 5 mm / 0.5 deg (finer than the planner's
// 1 cm / 1 deg), with the margins down to 0.1 mm: nothing may overlap that the segment's
// rule does not allow to touch.
TEST_F(DefaultScene, EveryStateAlongEveryPlanIsCollisionFree) {
  for (const ScenePlan& p : *plans_) {
    ASSERT_TRUE(p.outcome->ok()) << p.object;
    const ManipulationPlan& plan = p.outcome->plan();
    long states = 0;
    int contacts = 0;
    double smallest = std::numeric_limits<double>::infinity();
    std::string closest;
    for (const PlanSegment& s : plan.segments) {
      StageRules r = s.rules;
      r.margin = r.self_margin = 1e-4;
      r.step_m = 0.005;
      r.step_rad = 0.5 * kDeg;
      const CollisionChecker c(planner_->collision_model(), p.scene,
                               s.target_in_scene ? &plan.target : nullptr, plan.arm,
                               neutral_state(), r);
      for (std::size_t i = 0; i < s.samples.size(); ++i) {
        const JointVector& b = s.samples[i].q;
        const JointVector a = i == 0 ? b : s.samples[i - 1].q;
        const int n = i == 0 ? 1 : c.motion_steps(a, b);
        for (int k = i == 0 ? 0 : 1; k <= n; ++k) {
          const JointVector q = a + (b - a) * (static_cast<double>(k) / n);
          ++states;
          if (const auto hit = c.first_contact(q)) {
            if (contacts++ == 0)
              ADD_FAILURE() << p.object << " " << to_string(s.kind) << " t=" << s.samples[i].t
                            << ": " << hit->a << " - " << hit->b << " " << hit->distance;
          }
        }
        if (i % 25 == 0) {
          const Contact w = c.worst_pair(b);
          if (w.distance < smallest) {
            smallest = w.distance;
            closest = std::string(to_string(s.kind)) + ": " + w.a + " - " + w.b;
          }
        }
      }
    }
    std::printf(
        "[ measure  ] %-15s %6ld states checked, %d in contact; smallest gap %.1f mm (%s)\n",
        p.object.c_str(), states, contacts, 1e3 * smallest, closest.c_str());
    EXPECT_EQ(contacts, 0) << p.object;
  }
}

TEST_F(DefaultScene, TrajectoriesRespectJointAndVelocityLimitsAndAreContinuous) {
  for (const ScenePlan& p : *plans_) {
    ASSERT_TRUE(p.outcome->ok()) << p.object;
    const ManipulationPlan& plan = p.outcome->plan();
    const robot::ArmModel& arm = model_->arm(plan.arm);
    const auto traj = plan.trajectory();
    ASSERT_GE(traj.size(), 2u);
    EXPECT_EQ(traj.front().q, arm_q(neutral_state(), plan.arm)) << p.object;
    EXPECT_EQ(traj.front().t, 0.0);
    double worst_velocity = 0, worst_difference = 0;
    for (std::size_t i = 0; i < traj.size(); ++i) {
      const TimedWaypoint& w = traj[i];
      EXPECT_TRUE((w.q.array() >= arm.lower.array()).all() &&
                  (w.q.array() <= arm.upper.array()).all())
          << p.object << " t=" << w.t;
      worst_velocity =
          std::max(worst_velocity, (w.qd.cwiseAbs().cwiseQuotient(arm.max_velocity)).maxCoeff());
      if (i == 0) continue;
      const double dt = w.t - traj[i - 1].t;
      ASSERT_GT(dt, 0) << p.object << " at sample " << i;
      const JointVector rate = (w.q - traj[i - 1].q).cwiseAbs() / dt;
      worst_difference =
          std::max(worst_difference, rate.cwiseQuotient(arm.max_velocity).maxCoeff());
    }
    std::printf(
        "[ measure  ] %-15s %zu samples over %.2f s: peak joint speed %.0f %% of the limit "
        "(reported), %.0f %% (finite differences)\n",
        p.object.c_str(), traj.size(), plan.duration(), 100 * worst_velocity,
        100 * worst_difference);
    EXPECT_LE(worst_velocity, 1.0 + 1e-9) << p.object;
    EXPECT_LE(worst_difference, 1.0 + 1e-6) << p.object;
    // Segments join where the previous one ended.
    for (std::size_t k = 1; k < plan.segments.size(); ++k) {
      EXPECT_EQ(plan.segments[k].samples.front().q, plan.segments[k - 1].samples.back().q);
      EXPECT_EQ(plan.segments[k].samples.front().t, plan.segments[k - 1].samples.back().t);
    }
  }
}

// The contact stages are straight lines of the tool, from the candidate's start pose.
TEST_F(DefaultScene, ApproachAndPokeAreStraightToolLines) {
  for (const ScenePlan& p : *plans_) {
    ASSERT_TRUE(p.outcome->ok()) << p.object;
    const ManipulationPlan& plan = p.outcome->plan();
    const robot::ArmModel& arm = model_->arm(plan.arm);
    for (const PlanSegment& s : plan.segments) {
      if (s.kind != SegmentKind::approach && s.kind != SegmentKind::poke) continue;
      const Eigen::Vector3d a = robot::endpoint_pose(arm, s.path.front()).translation();
      const Eigen::Vector3d b = robot::endpoint_pose(arm, s.path.back()).translation();
      const Eigen::Vector3d want_a =
          plan.grasp ? plan.grasp->pre_grasp.translation() : plan.poke->start.translation();
      const Eigen::Vector3d want_b =
          plan.grasp ? plan.grasp->grasp.translation() : plan.poke->end.translation();
      EXPECT_LT((a - want_a).norm(), 1e-3) << p.object;
      EXPECT_LT((b - want_b).norm(), 1e-3) << p.object;
      double off_line = 0;
      for (const TimedWaypoint& w : s.samples) {
        const Eigen::Vector3d x = robot::endpoint_pose(arm, w.q).translation();
        const Eigen::Vector3d u = (b - a).normalized();
        off_line = std::max(off_line, ((x - a) - u * u.dot(x - a)).norm());
      }
      EXPECT_LT(off_line, 1e-3) << p.object << " " << to_string(s.kind);
    }
    if (plan.poke) {
      std::printf(
          "[ measure  ] %-15s pushed along (%+.2f, %+.2f) by %.0f mm, predicted clearance %.0f "
          "mm\n",
          p.object.c_str(), plan.poke->direction.x(), plan.poke->direction.y(),
          1e3 * plan.poke->push_distance, 1e3 * plan.poke->clearance);
    }
  }
}

// Where the held object is, seen from the head camera, at each sample of one kind of segment
// of a grasp: in the image and depth range or not, and the line of sight in the object's frame
// against the hand's direction from it (elevation: 90 side-on, 180 looking at the underside)
// and about it (azimuth: which side faces the camera).
struct HeldSample {
  double t = 0;
  bool in_image = false;
  double elevation_deg = 0, azimuth = 0;
};

std::vector<HeldSample> held_samples(const ScenePlan& p, const ManipulationPlan& plan, SegmentKind kind,
                                     const robot::RobotModel& model, const sim::Scene& scene) {
  const sim::Camera& cam = scene.camera;
  const robot::ArmModel& arm = model.arm(plan.arm);
  const auto segment = std::find_if(plan.segments.begin(), plan.segments.end(),
                                    [&](const PlanSegment& s) { return s.kind == kind; });
  const auto approach = std::find_if(plan.segments.begin(), plan.segments.end(),
                                     [](const PlanSegment& s) { return s.kind == SegmentKind::approach; });
  if (segment == plan.segments.end() || approach == plan.segments.end()) return {};
  const Eigen::Isometry3d T_base_world = p.scene.T_world_base.inverse();
  const Eigen::Isometry3d T_base_box = T_base_world * p.estimate.T_world_object;
  const Eigen::Isometry3d T_endpoint_object = robot::endpoint_pose(arm, approach->path.back()).inverse() * T_base_box;
  const Eigen::Isometry3d T_base_camera = T_base_world * sim::camera_pose_in_world(scene, model.head());
  const Eigen::Isometry3d T_camera_base = T_base_camera.inverse();
  // In the object's frame: the hand's direction (fixed) and the camera's.
  const Eigen::Vector3d hand = -T_endpoint_object.linear().transpose().col(2);
  const Eigen::Vector3d across = hand.unitOrthogonal(), across2 = hand.cross(across);
  std::vector<HeldSample> out;
  for (const TimedWaypoint& w : segment->samples) {
    const Eigen::Isometry3d T_base_object = robot::endpoint_pose(arm, w.q) * T_endpoint_object;
    const Eigen::Vector3d pc = T_camera_base * T_base_object.translation();
    const double u = cam.fx * pc.x() / pc.z() + cam.cx, v = cam.fy * pc.y() / pc.z() + cam.cy;
    const Eigen::Vector3d c = (T_base_object.inverse() * T_base_camera.translation()).normalized();
    out.push_back({.t = w.t,
                   .in_image = pc.z() >= cam.min_depth && pc.z() <= cam.max_depth && u >= 0 && v >= 0 &&
                               u <= cam.width && v <= cam.height,
                   .elevation_deg = std::acos(std::clamp(c.dot(hand), -1.0, 1.0)) / kDeg,
                   .azimuth = std::atan2(c.dot(across2), c.dot(across))});
  }
  return out;
}

// The grasped object stays in the head camera's image and depth range while it is turned,
// for at least a recording's length (500 frames at 20 FPS); the hand stays beside it in the
// image (its direction from the object nearly square to the line of sight: from above it hid
// most of the figure) while the object spins, so that every side comes round to face the
// camera, and it tilts the object's ends into view.
TEST_F(DefaultScene, GraspedObjectIsShownToTheCameraFromAllSides) {
  for (const ScenePlan& p : *plans_) {
    ASSERT_TRUE(p.outcome->ok()) << p.object;
    const ManipulationPlan& plan = p.outcome->plan();
    if (plan.kind != PlanKind::grasp) continue;
    const std::vector<HeldSample> view = held_samples(p, plan, SegmentKind::view, *model_, *scene_);
    ASSERT_FALSE(view.empty()) << p.object;
    std::vector<double> azimuths;
    double elevation_lo = 180, elevation_hi = 0;
    int outside = 0, hand_beside = 0;
    for (const HeldSample& h : view) {
      outside += !h.in_image;
      elevation_lo = std::min(elevation_lo, h.elevation_deg);
      elevation_hi = std::max(elevation_hi, h.elevation_deg);
      hand_beside += h.elevation_deg > 70;
      azimuths.push_back(h.azimuth);
    }
    const double duration = view.back().t - view.front().t;
    // The widest arc of azimuths seen: 360 degrees less the largest gap between them.
    std::sort(azimuths.begin(), azimuths.end());
    double gap = azimuths.front() + 2 * std::numbers::pi - azimuths.back();
    for (std::size_t i = 1; i < azimuths.size(); ++i) gap = std::max(gap, azimuths[i] - azimuths[i - 1]);
    const double arc = 360 - gap / kDeg;
    const double beside = static_cast<double>(hand_beside) / static_cast<double>(view.size());
    const double fps = scene_->camera.fps;
    std::printf(
        "[ measure  ] %s view: %.1f s (%d frames at %.0f FPS), %d/%d keyframes, sides facing the "
        "camera over %.0f deg about the gripper's axis, the line of sight %.0f..%.0f deg from the "
        "hand's direction, over 70 deg in %.0f %% of the samples, %d samples off-image\n",
        p.object.c_str(), duration, static_cast<int>(std::lround(duration * fps)), fps,
        plan.view_keyframes_reached, plan.view_keyframes_requested, arc, elevation_lo, elevation_hi,
        100 * beside, outside);
    EXPECT_GE(duration, planner_->options().view.duration_s() - 1e-6);
    EXPECT_EQ(outside, 0);
    EXPECT_GE(arc, 300);                            // the sides all come round
    EXPECT_GE(beside, 0.7);                         // with the hand beside the object
    EXPECT_GE(elevation_hi - elevation_lo, 40);     // and the ends tilt into view
  }
}

// After the spin, the figure is turned upside down in view, its underside towards the camera
// (which the spin never shows: the line of sight stays within 97 deg of the hand's
// direction), and back to where the spin ended, ready for the carry.
TEST_F(DefaultScene, AGraspedObjectsUndersideIsTurnedToTheCamera) {
  for (const ScenePlan& p : *plans_) {
    const ManipulationPlan& plan = p.outcome->plan();
    if (plan.kind != PlanKind::grasp) continue;
    ASSERT_TRUE(plan.underside_facing_deg) << p.object << ": no underside view";
    const std::vector<HeldSample> under = held_samples(p, plan, SegmentKind::underside, *model_, *scene_);
    ASSERT_FALSE(under.empty()) << p.object;
    int outside = 0;
    double facing_lo = 180, facing_s = 0;
    for (std::size_t i = 0; i < under.size(); ++i) {
      const double facing = 180 - under[i].elevation_deg;  // the underside's direction from the line of sight
      outside += !under[i].in_image;
      facing_lo = std::min(facing_lo, facing);
      if (facing <= 45 && i > 0) facing_s += under[i].t - under[i - 1].t;
    }
    std::printf("[ measure  ] %s underside: %.1f s, facing the camera within %.0f deg (planned %.0f), "
                "within 45 deg for %.1f s, %d samples off-image\n",
                p.object.c_str(), under.back().t - under.front().t, facing_lo, *plan.underside_facing_deg,
                facing_s, outside);
    EXPECT_EQ(outside, 0);
    EXPECT_LE(facing_lo, 40);
    EXPECT_GE(facing_s, 2.0);
    const auto u = std::find_if(plan.segments.begin(), plan.segments.end(),
                                [](const PlanSegment& s) { return s.kind == SegmentKind::underside; });
    EXPECT_EQ(u->path.front(), u->path.back()) << "it ends where the spin ended";
    // Not asked for, there is none.
    PlanRequest r;
    r.target = p.estimate;
    r.current = neutral_state();
    r.T_world_camera = sim::camera_pose_in_world(*scene_, model_->head());
    r.grasp.show_underside = false;
    const PlanOutcome without = planner_->plan(p.scene, r);
    ASSERT_TRUE(without.ok());
    EXPECT_FALSE(without.plan().underside_facing_deg);
    EXPECT_TRUE(std::none_of(without.plan().segments.begin(), without.plan().segments.end(),
                             [](const PlanSegment& s) { return s.kind == SegmentKind::underside; }));
  }
}

// underside_view itself: from the end of the figure's spin it finds the pose for the head
// camera, and none for a camera behind the robot, whose hold points no arm reaches.
TEST_F(DefaultScene, AnUndersideViewIsFoundOnlyWhereTheArmReaches) {
  const auto figure = std::find_if(plans_->begin(), plans_->end(), [](const ScenePlan& p) { return p.object == "yellow_figure"; });
  ASSERT_NE(figure, plans_->end());
  const ManipulationPlan& plan = figure->outcome->plan();
  const auto segment = [&](SegmentKind kind) {
    return *std::find_if(plan.segments.begin(), plan.segments.end(), [&](const PlanSegment& s) { return s.kind == kind; });
  };
  const PlanSegment& view = segment(SegmentKind::view);
  const robot::ArmModel& arm = model_->arm(plan.arm);
  const Eigen::Isometry3d T_base_world = figure->scene.T_world_base.inverse();
  const Eigen::Isometry3d T_endpoint_object = robot::endpoint_pose(arm, segment(SegmentKind::approach).path.back()).inverse() *
                                              T_base_world * figure->estimate.T_world_object;
  const CollisionChecker carrying(planner_->collision_model(), figure->scene, nullptr, plan.arm, neutral_state(), view.rules);
  const Eigen::Isometry3d T_base_camera = T_base_world * sim::camera_pose_in_world(*scene_, model_->head());
  const double radius = figure->estimate.extents.maxCoeff() / 2;
  const auto found = underside_view(carrying, view.path.back(), T_endpoint_object, T_base_camera, radius,
                                    planner_->options().view);
  ASSERT_TRUE(found);
  EXPECT_LE(found->facing_deg, UndersideOptions{}.max_facing_deg);
  EXPECT_GE(found->turn_keyframes, 1);
  EXPECT_GT(found->path.size(), static_cast<std::size_t>(found->turn_keyframes)) << "the sweep reached some of its tilts";
  for (const JointVector& q : found->path) EXPECT_TRUE(carrying.valid(q));
  // The same camera turned round and moved 2 m behind the robot.
  Eigen::Isometry3d behind = T_base_camera;
  behind.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()) * T_base_camera.linear();
  behind.translation() = Eigen::Vector3d(-2.0, 0.0, T_base_camera.translation().z());
  EXPECT_FALSE(underside_view(carrying, view.path.back(), T_endpoint_object, behind, radius, planner_->options().view));
}

TEST_F(DefaultScene, UnreachableObjectGivesTypedFailure) {
  PlanRequest r;
  r.target.name = "far_away";
  r.target.T_world_object.translation() = Eigen::Vector3d(2.5, 0.0, 0.80);
  r.target.extents = Eigen::Vector3d(0.05, 0.05, 0.05);
  r.current = neutral_state();
  const PlanOutcome out = planner_->plan(planning_scene_from(*scene_), r);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.failure().reason, FailureReason::unreachable) << out.failure().detail;
  std::printf("[ measure  ] far object: %s (%s)\n", to_string(out.failure().reason),
              out.failure().detail.c_str());
}

TEST_F(DefaultScene, BadInputAndAStartInContactGiveTypedFailures) {
  PlanRequest r;
  r.target = (*plans_)[0].estimate;
  r.current = neutral_state();
  PlanRequest nan_pose = r;
  nan_pose.target.T_world_object.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner_->plan((*plans_)[0].scene, nan_pose).failure().reason,
            FailureReason::invalid_input);
  PlanRequest flat = r;
  flat.target.extents.z() = 0;
  EXPECT_EQ(planner_->plan((*plans_)[0].scene, flat).failure().reason,
            FailureReason::invalid_input);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Vector3d& bad : std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0, 0)}) {
    PlanRequest regrasp = r;
    regrasp.grasp.closing_across = bad;
    const PlanOutcome o = planner_->plan((*plans_)[0].scene, regrasp);
    ASSERT_FALSE(o.ok());
    EXPECT_EQ(o.failure().reason, FailureReason::invalid_input);
    EXPECT_NE(o.failure().detail.find("closing direction"), std::string::npos) << o.failure().detail;
  }
  PlanRequest outside = r;
  outside.current.left[3] = 3.0;  // e1's upper limit is 2.618
  EXPECT_EQ(planner_->plan((*plans_)[0].scene, outside).failure().reason,
            FailureReason::invalid_input);
  // The left gripper pressed into the table: that arm cannot start.
  const robot::ArmModel& arm = model_->arm(robot::Side::left);
  const double table_z = (*plans_)[0].scene.table.T_base_top.translation().z();
  Eigen::Isometry3d into = Eigen::Isometry3d::Identity();
  into.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  into.translation() = Eigen::Vector3d(0.75, 0.45, table_z - 0.01);
  const robot::IkResult ik = robot::solve_ik(arm, into, robot::baxter_neutral_configuration());
  ASSERT_TRUE(ik.solved());
  PlanRequest stuck = r;
  stuck.current.left = ik.q;
  stuck.arm = robot::Side::left;
  const PlanOutcome out = planner_->plan((*plans_)[0].scene, stuck);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.failure().reason, FailureReason::in_collision) << out.failure().detail;
  EXPECT_NE(out.failure().detail.find("start state"), std::string::npos) << out.failure().detail;
}

TEST(GraspGenerator, FigureFitsBoxesDoNot) {
  const robot::RobotModel model = robot::baxter_model();
  const RobotCollisionModel robot(model);
  const GripperGeometry g = gripper_geometry(robot, robot::Side::right);
  std::printf(
      "[ measure  ] gripper: open %.1f mm, closed %.1f mm, palm %.1f mm behind the endpoint, "
      "tips %.1f mm beyond, finger half thickness %.1f mm, body half height %.1f mm\n",
      1e3 * g.open_width, 1e3 * g.closed_width, 1e3 * g.palm_depth, 1e3 * g.tip_beyond,
      1e3 * g.finger_half_thickness, 1e3 * g.body_half_height);
  EXPECT_GT(g.palm_depth, 0.05);
  EXPECT_LT(g.tip_beyond, 0.01);
  const sim::Scene scene = sim::default_scene();
  const PlanningScene planning = planning_scene_from(scene);
  const Eigen::Isometry3d T_base_world = planning.T_world_base.inverse();
  const double table_z = planning.table.T_base_top.translation().z();
  for (const sim::SceneObject& o : scene.objects) {
    const TargetBox box = target_box(estimate_from_object(o), T_base_world);
    const auto grasps = generate_grasps(box, g, table_z, Eigen::Vector3d(0, -0.26, 0.13));
    if (o.name == "yellow_figure") {
      ASSERT_FALSE(grasps.empty());
      EXPECT_EQ(grasps.front().kind, GraspCandidate::Kind::top_down);
      for (const GraspCandidate& c : grasps) {
        EXPECT_LE(c.width + 2 * GraspOptions{}.finger_clearance, g.open_width);
        EXPECT_NEAR((c.pre_grasp.translation() - c.grasp.translation()).norm(), 0.10, 1e-12);
        // The fingertips stay above the table.
        EXPECT_GT(c.grasp.translation().z() - g.tip_beyond - table_z, 0.01) << c.label;
      }
    } else {
      EXPECT_TRUE(grasps.empty()) << o.name;
    }
  }
}

// A perceived round object (model_box's upright cylinder: a box 2 r wide, marked round) is 2 r
// across whichever way the fingers close, not a box's sqrt(2) more between its axes, so the
// grasps spread around it are all judged as wide as its diameter.
TEST(GraspGenerator, ARoundTargetIsAsWideAsItsDiameterEveryWay) {
  const robot::RobotModel model = robot::baxter_model();
  const RobotCollisionModel robot(model);
  const GripperGeometry g = gripper_geometry(robot, robot::Side::right);
  const PlanningScene planning = planning_scene_from(sim::default_scene());
  const double table_z = planning.table.T_base_top.translation().z();
  ObjectEstimate e;
  e.name = "round";
  e.kind = sim::ShapeKind::kCylinder;
  e.extents = Eigen::Vector3d(0.048, 0.048, 0.076);
  e.T_world_object.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  e.T_world_object.translation() = Eigen::Vector3d(0.74, -0.05, table_z + 0.038);
  const TargetBox box = target_box(e, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(box.round());
  for (int i = 0; i < 16; ++i) {
    const double a = i * std::numbers::pi / 8;
    EXPECT_NEAR(box.half_extent_along(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 0.024, 1e-12) << a;
  }
  EXPECT_NEAR(box.half_extent_along(Eigen::Vector3d::UnitZ()), 0.038, 1e-12);
  const auto grasps = generate_grasps(box, g, table_z, Eigen::Vector3d(0, -0.26, 0.13));
  ASSERT_FALSE(grasps.empty());
  for (const GraspCandidate& c : grasps) EXPECT_NEAR(c.width, 0.048, 1e-12) << c.label;
}

TEST(PokeGenerator, PushesKeepTheObjectOnTheTableAndAwayFromOthers) {
  const robot::RobotModel model = robot::baxter_model();
  const RobotCollisionModel robot(model);
  const GripperGeometry g = gripper_geometry(robot, robot::Side::left);
  sim::Scene scene = sim::default_scene();
  // Move the gray box to the table's left edge: no push may carry it over the edge.
  sim::SceneObject& box_object = scene.objects[0];
  ASSERT_EQ(box_object.name, "gray_box");
  box_object.T_world_object.translation().y() = 0.52;
  const PlanningScene planning = planning_scene_from(scene, box_object.name);
  const TargetBox box =
      target_box(estimate_from_object(box_object), planning.T_world_base.inverse());
  const auto pokes = generate_pokes(box, planning, g);
  ASSERT_FALSE(pokes.empty());
  const Eigen::Isometry3d T_top_base = planning.table.T_base_top.inverse();
  for (const PokeCandidate& p : pokes) {
    const Eigen::Vector3d after = T_top_base * (box.centre() + p.direction * p.push_distance);
    EXPECT_LT(after.y() + 0.075, planning.table.size.y() / 2) << p.direction.transpose();
    // Start before the object, end past its centre, at about half its height.
    EXPECT_LT((p.start.translation() - box.centre()).dot(p.direction),
              -box.half_extent_along(p.direction));
    EXPECT_NEAR((p.end.translation() - box.centre()).dot(p.direction), PokeOptions{}.past_centre,
                1e-12);
    EXPECT_NEAR(p.start.translation().z(), p.end.translation().z(), 1e-12);
  }
  // The best direction does not push towards the table edge it is near.
  EXPECT_LT(pokes.front().direction.y(), 0.5);
}

TEST(TimeParameterization, ProfilesStayWithinLimitsAndPassEveryVertex) {
  std::mt19937 rng(std::random_device{}());
  const robot::RobotModel model = robot::baxter_model();
  const robot::ArmModel& arm = model.arm(robot::Side::left);
  const TimingLimits limits{arm.max_velocity * 0.5, arm.max_velocity};
  for (const Blend blend : {Blend::stop_at_vertices, Blend::one_profile}) {
    std::vector<JointVector> path{robot::baxter_neutral_configuration()};
    std::normal_distribution<double> step(0, blend == Blend::one_profile ? 0.01 : 0.4);
    for (int i = 0; i < 12; ++i) {
      JointVector d;
      for (int j = 0; j < robot::kArmDof; ++j) d[j] = step(rng);
      path.push_back(path.back() + d);
    }
    const auto samples = time_parameterize(path, limits, blend, 1.5, 0.01);
    EXPECT_EQ(samples.front().t, 1.5);
    EXPECT_EQ(samples.front().q, path.front());
    EXPECT_EQ(samples.back().q, path.back());
    EXPECT_EQ(samples.back().qd, JointVector::Zero());
    std::size_t vertex = 1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_LE((samples[i].qd.cwiseAbs() - limits.max_velocity).maxCoeff(), 1e-9);
      if (i > 0) {
        const double dt = samples[i].t - samples[i - 1].t;
        ASSERT_GT(dt, 0);
        EXPECT_LE(dt, 0.01 + 1e-9);
        const JointVector rate = (samples[i].q - samples[i - 1].q).cwiseAbs() / dt;
        EXPECT_LE((rate - limits.max_velocity).maxCoeff(), 1e-6);
      }
      if (vertex < path.size() && (samples[i].q - path[vertex]).norm() < 1e-9) ++vertex;
    }
    EXPECT_EQ(vertex, path.size()) << "a vertex was not sampled";
  }
  const Trapezoid t(2.0, 1.0, 4.0);
  EXPECT_NEAR(t.position(t.duration()), 2.0, 1e-12);
  EXPECT_NEAR(t.time_at(t.position(0.3)), 0.3, 1e-12);
  EXPECT_NEAR(t.time_at(t.position(1.9)), 1.9, 1e-12);
  EXPECT_NEAR(t.duration(), 2.0 / 1.0 + 1.0 / 4.0, 1e-12);
}

}  // namespace
}  // namespace slamm::planning
