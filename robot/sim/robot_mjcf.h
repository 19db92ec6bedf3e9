// The robot as MJCF bodies: every link of the description becomes a body nested as the joint
// tree says (fixed joints: no MuJoCo joint; revolute: hinge; prismatic: slide), with the
// description's collision shapes as geoms, joint ranges = limits, and a position actuator on
// every movable joint (ctrlrange = limits, forcerange = effort).
//
// What the description does not hold and is chosen here: masses (geom density), reflected
// motor inertia (armature), joint damping and the position gains. Baxter's own controller
// compensates gravity, and so does the physics world (physics_world.cpp), so the gains only
// have to reject disturbances and tracking errors, not carry the arm's weight.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

// Servo of one joint: MuJoCo position actuator tau = kp (target - q), saturated at the joint's
// effort limit, plus joint damping (integrated implicitly by MuJoCo, so any value is stable)
// and armature (the gearbox's reflected inertia, which also keeps light links stable at a
// 2 ms step).
struct JointServo {
  double kp = 0;        // N m / rad (N / m for prismatic)
  double damping = 0;   // N m s / rad (N s / m)
  double armature = 0;  // kg m^2 (kg)
};

struct RobotPhysicsOptions {
  // Critically damped at about 40 rad/s against each joint's inertia at the neutral pose,
  // armature included (measured in MuJoCo: s0 6.6, s1 5.6, e0 1.6, e1 1.6, w0 0.20, w1 0.19,
  // w2 0.09 kg m^2): kp = 40^2 I, damping = 2 * 40 I. The effort limit (forcerange) bounds what
  // the servo may add to the gravity compensation.
  std::array<JointServo, robot::kArmDof> arm{{{10000, 500, 0.5},
                                              {9000, 450, 0.5},
                                              {2500, 130, 0.3},
                                              {2500, 130, 0.3},
                                              {320, 16, 0.08},
                                              {300, 15, 0.08},
                                              {140, 7, 0.08}}};
  JointServo head{270, 13, 0.1};  // 0.17 kg m^2 about the pan axis
  // Fingers (0.21 kg with armature): stiffer than 40 rad/s so that a finger closing on an
  // object 15 mm short of its target squeezes with the full 20 N effort.
  JointServo finger{2000, 40, 0.2};
  // Every link is given the density of water: the arm comes out at about 24 kg, the URDF's
  // inertials sum to about 20 kg.
  double density = 1000;
  // Sliding friction of every robot geom; MuJoCo uses the larger of two geoms' coefficients,
  // so against the objects (0.5-0.6) theirs decides. Grippier fingers (1.0) were tried: with a
  // finger face tilted 0.4 rad, a poke wedged the 35 mm button into the table and MuJoCo
  // threw it 6 m. A grasp needs little: 0.5 holds the 60 g figure at 0.6 N of squeeze.
  double friction = 0.3;
  // Contact dimensionality of the fingers' geoms (MuJoCo takes the larger of a pair's). 3: point
  // contacts, which let a held object pivot freely about the fingers' axis (the default scene's
  // figure swings ~4.6 deg as the hand turns it, and turned upside down to show its underside it
  // turns over about that axis and falls out). 4 adds torsional friction about the contact
  // normal, as a finger pad's patch has (the pair's larger torsional coefficient, 0.005 m: with
  // the 20 N squeeze 0.1 N m): the figure then stays in the fingers upside down
  // (PlanExecution.AFigureTurnedUpsideDownStaysOnlyInFingersThatResistTorsion). The default
  // stays 3: with 4, the default scene's second grasp, across the figure's goggles, let it slip
  // out (again in session 29, with either order of E's sums), and the loop's numbers were all
  // measured with 3.
  int finger_condim = 3;
};

// Names in the generated model.
std::string robot_body_name(const std::string& link);    // "robot/<link>"
std::string robot_joint_name(const std::string& joint);  // "robot/<joint>" (joint and actuator)

// Robot geoms collide with the world (table, floor, objects) but never with each other: the
// planner keeps the arms apart, and MuJoCo's parent-child filter would miss the capsules of
// non-adjacent links that overlap by construction at the elbows.
inline constexpr int kRobotContype = 2;
inline constexpr int kRobotConaffinity = 1;

// The <body> tree of the robot, rooted at T_world_base, for inside <worldbody>.
std::string robot_bodies_mjcf(const robot::RobotModel& model, const Pose& T_world_base,
                              const RobotPhysicsOptions& options);
// The <actuator> children (one <position> per movable joint), without the enclosing element.
std::string robot_actuators_mjcf(const robot::RobotModel& model,
                                 const RobotPhysicsOptions& options);

// The servo this model gives a joint (by description joint index); nullopt for fixed joints.
std::optional<JointServo> joint_servo(const robot::RobotModel& model, std::size_t joint,
                                      const RobotPhysicsOptions& options);

}  // namespace slamm::sim
