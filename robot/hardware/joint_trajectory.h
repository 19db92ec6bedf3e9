// A joint trajectory as the hardware interface takes it: timed waypoints per arm, times in
// seconds from the moment the command starts. An arm without waypoints holds still.
//
// What the arm does between waypoints is defined here, once, for the safety layer and every
// backend: a C1 piecewise cubic (Hermite) through the arm's position at t = 0 and each
// waypoint, at rest at both ends, with velocities at the waypoints chosen by the
// Fritsch-Carlson rule (a weighted mean of the neighbouring slopes, zero where the motion of
// a joint reverses, limited to three times the smaller slope). That rule keeps each joint
// monotone between waypoints - it never overshoots a waypoint, so limits checked at the
// waypoints hold in between - and it gives finite accelerations, so a servo can feed them
// forward. A waypoint at t = 0 stands for the start itself (see SafetyLimits).
#pragma once

#include <array>
#include <vector>

#include "robot/kinematics/description.h"
#include "robot/kinematics/robot_model.h"

namespace slamm::hardware {

using robot::JointVector;
using robot::Side;

struct ArmWaypoint {
  double time = 0;  // s from the start of the command
  JointVector q = JointVector::Zero();
};

struct JointTrajectory {
  std::array<std::vector<ArmWaypoint>, 2> arms;  // indexed by Side

  std::vector<ArmWaypoint>& arm(Side s) { return arms[static_cast<std::size_t>(s)]; }
  const std::vector<ArmWaypoint>& arm(Side s) const { return arms[static_cast<std::size_t>(s)]; }
  bool empty() const { return arms[0].empty() && arms[1].empty(); }
  // Time of the last waypoint of either arm (0 when empty).
  double duration() const;
};

struct ArmSample {
  JointVector q = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  JointVector acceleration = JointVector::Zero();
};

// The motion of one arm that a list of waypoints commands, from `start` (where the arm is at
// t = 0). The waypoints must be finite with strictly increasing times >= 0 (the safety layer
// checks that before anyone builds one of these).
class ArmSpline {
 public:
  ArmSpline(const std::vector<ArmWaypoint>& waypoints, const JointVector& start);

  // At rest at the start before t = 0, at rest at the last waypoint after it.
  ArmSample at(double t) const;
  double duration() const { return times_.back(); }

  // Segments run between consecutive knots: the start (t = 0) and the waypoints.
  std::size_t segment_count() const { return times_.size() - 1; }
  double segment_start(std::size_t i) const { return times_[i]; }
  double segment_end(std::size_t i) const { return times_[i + 1]; }
  // The largest |velocity| of each joint within segment i (exact: the velocity of a cubic is
  // a quadratic).
  JointVector peak_velocity(std::size_t i) const;

 private:
  std::vector<double> times_;
  std::vector<JointVector> positions_, velocities_;
};

}  // namespace slamm::hardware
