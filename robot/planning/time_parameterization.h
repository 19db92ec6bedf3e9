// Timing of joint-space polylines within the joint velocity and acceleration limits. Every
// joint follows the same path parameter s(t), so the joints stay synchronised and the arm
// moves along the straight joint-space pieces it was checked on; s(t) is a trapezoidal
// velocity profile (accelerate, cruise, decelerate). Two ways to apply it:
//   stop_at_vertices: one rest-to-rest profile per piece (sparse planner paths: every corner
//                     is a stop, so no corner is cut and no velocity jumps),
//   one_profile:      one profile over the whole polyline, s counting pieces (dense Cartesian
//                     lines whose pieces are nearly collinear).
#pragma once

#include <limits>
#include <vector>

#include "robot/kinematics/robot_model.h"

namespace slamm::planning {

using robot::JointVector;

struct TimedWaypoint {
  double t = 0;                          // s, from the start of the whole plan
  JointVector q = JointVector::Zero();   // rad
  JointVector qd = JointVector::Zero();  // rad/s
};

struct TimingLimits {
  JointVector max_velocity;      // rad/s, per joint
  JointVector max_acceleration;  // rad/s^2, per joint
};

enum class Blend { stop_at_vertices, one_profile };

// A trapezoidal profile over distance `length` from rest to rest.
struct Trapezoid {
  double length = 0, peak = 0, accel = 0, t_accel = 0, t_cruise = 0;
  Trapezoid(double length, double max_velocity, double max_acceleration);
  double duration() const { return 2 * t_accel + t_cruise; }
  double position(double t) const;
  double velocity(double t) const;
  double time_at(double s) const;  // inverse of position()
};

// Samples every `dt` seconds and at every vertex of `path`, starting at time t0 (the first
// sample is path.front() at t0, the last path.back() at rest). `max_piece_rate` caps ds/dt in
// one_profile mode (pieces per second: tool speed / step length for Cartesian lines).
std::vector<TimedWaypoint> time_parameterize(
    const std::vector<JointVector>& path, const TimingLimits& limits, Blend blend, double t0,
    double dt, double max_piece_rate = std::numeric_limits<double>::infinity());

// Holds q still for `duration` seconds (gripper actions), sampled every dt.
std::vector<TimedWaypoint> hold(const JointVector& q, double t0, double duration, double dt);

// The limits of a motion slowed down by `factor` in time (velocities x 1/factor,
// accelerations x 1/factor^2): every trapezoid then lasts exactly `factor` times as long.
TimingLimits slowed(const TimingLimits& limits, double factor);

}  // namespace slamm::planning
