#include "robot/planning/time_parameterization.h"

#include <algorithm>
#include <cmath>

namespace slamm::planning {
namespace {

// The largest ds/dt and d2s/dt2 for which piece `delta` (dq per unit s) keeps every joint
// within its limits.
void rate_limits(const JointVector& delta, const TimingLimits& limits, double& v, double& a) {
  for (int j = 0; j < robot::kArmDof; ++j) {
    const double d = std::abs(delta[j]);
    if (d == 0) continue;
    v = std::min(v, limits.max_velocity[j] / d);
    a = std::min(a, limits.max_acceleration[j] / d);
  }
}

void push_sample(std::vector<TimedWaypoint>& out, double t, const JointVector& q,
                 const JointVector& qd) {
  if (!out.empty() && t <= out.back().t + 1e-9) {
    out.back().q = q;  // a vertex that coincides with a grid time: keep one sample
    out.back().qd = qd;
    return;
  }
  out.push_back({t, q, qd});
}

}  // namespace

Trapezoid::Trapezoid(double len, double max_velocity, double max_acceleration)
    : length(len), accel(max_acceleration) {
  if (length <= 0) return;
  if (length >= max_velocity * max_velocity / accel) {
    peak = max_velocity;
    t_accel = peak / accel;
    t_cruise = (length - peak * peak / accel) / peak;
  } else {
    peak = std::sqrt(length * accel);
    t_accel = peak / accel;
  }
}

double Trapezoid::position(double t) const {
  if (length <= 0) return 0;
  t = std::clamp(t, 0.0, duration());
  if (t < t_accel) return 0.5 * accel * t * t;
  if (t < t_accel + t_cruise) return 0.5 * peak * t_accel + peak * (t - t_accel);
  const double r = duration() - t;
  return length - 0.5 * accel * r * r;
}

double Trapezoid::velocity(double t) const {
  if (length <= 0) return 0;
  t = std::clamp(t, 0.0, duration());
  if (t < t_accel) return accel * t;
  if (t < t_accel + t_cruise) return peak;
  return accel * (duration() - t);
}

double Trapezoid::time_at(double s) const {
  if (length <= 0) return 0;
  s = std::clamp(s, 0.0, length);
  const double s_accel = 0.5 * peak * t_accel;
  if (s <= s_accel) return std::sqrt(2 * s / accel);
  if (s <= length - s_accel) return t_accel + (s - s_accel) / peak;
  return duration() - std::sqrt(2 * (length - s) / accel);
}

std::vector<TimedWaypoint> time_parameterize(const std::vector<JointVector>& path,
                                             const TimingLimits& limits, Blend blend, double t0,
                                             double dt, double max_piece_rate) {
  std::vector<TimedWaypoint> out;
  if (path.empty()) return out;
  out.push_back({t0, path.front(), JointVector::Zero()});
  const std::size_t pieces = path.size() - 1;
  if (blend == Blend::stop_at_vertices) {
    double t_start = t0;
    for (std::size_t k = 0; k < pieces; ++k) {
      const JointVector delta = path[k + 1] - path[k];
      double v = std::numeric_limits<double>::infinity(), a = v;
      rate_limits(delta, limits, v, a);
      if (!std::isfinite(v)) continue;  // a zero-length piece
      const Trapezoid p(1.0, v, a);
      // Grid times strictly inside the piece, then its end vertex at rest.
      for (double t = std::floor((t_start - t0) / dt + 1) * dt + t0; t < t_start + p.duration();
           t += dt) {
        const double tau = t - t_start;
        push_sample(out, t, path[k] + delta * p.position(tau), delta * p.velocity(tau));
      }
      t_start += p.duration();
      push_sample(out, t_start, path[k + 1], JointVector::Zero());
    }
    return out;
  }
  double v = max_piece_rate, a = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < pieces; ++k) rate_limits(path[k + 1] - path[k], limits, v, a);
  if (!std::isfinite(a)) return out;  // every piece has zero length
  const Trapezoid p(static_cast<double>(pieces), v, a);
  // The state at path parameter s (piece index + fraction) moving at ds/dt = sd.
  const auto state_at = [&](double s, double sd) {
    const auto k = std::min(pieces - 1, static_cast<std::size_t>(std::floor(s)));
    const JointVector delta = path[k + 1] - path[k];
    return std::pair{JointVector(path[k] + delta * (s - static_cast<double>(k))),
                     JointVector(delta * sd)};
  };
  std::size_t next_vertex = 1;
  for (double t = dt; t < p.duration(); t += dt) {
    // Vertices that come before this grid time go in first, at their own times.
    const double s = p.position(t);
    while (next_vertex < pieces && static_cast<double>(next_vertex) <= s) {
      const double tv = p.time_at(static_cast<double>(next_vertex));
      const auto [q, qd] = state_at(static_cast<double>(next_vertex), p.velocity(tv));
      push_sample(out, t0 + tv, q, qd);
      ++next_vertex;
    }
    const auto [q, qd] = state_at(s, p.velocity(t));
    push_sample(out, t0 + t, q, qd);
  }
  while (next_vertex < pieces) {
    const double tv = p.time_at(static_cast<double>(next_vertex));
    const auto [q, qd] = state_at(static_cast<double>(next_vertex), p.velocity(tv));
    push_sample(out, t0 + tv, q, qd);
    ++next_vertex;
  }
  push_sample(out, t0 + p.duration(), path.back(), JointVector::Zero());
  return out;
}

std::vector<TimedWaypoint> hold(const JointVector& q, double t0, double duration, double dt) {
  std::vector<TimedWaypoint> out;
  for (double t = 0; t < duration; t += dt) out.push_back({t0 + t, q, JointVector::Zero()});
  out.push_back({t0 + duration, q, JointVector::Zero()});
  return out;
}

TimingLimits slowed(const TimingLimits& limits, double factor) {
  return {limits.max_velocity / factor, limits.max_acceleration / (factor * factor)};
}

}  // namespace slamm::planning
