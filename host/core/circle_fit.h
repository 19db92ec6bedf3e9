// A circle through 2D points (an upright round object's cross-section, seen from one side):
// the algebraic least-squares fit (Kasa) as the start, then Gauss-Newton on the geometric
// distances, which the algebraic fit biases towards smaller circles when only an arc is seen.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace slamm {

struct CircleFit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
  double rms = 0;        // of the points' distances to the circle
  double arc_deg = 0;    // the arc the points cover: 360 less the widest gap between them
};

// nullopt for fewer than three points, or points on a line.
std::optional<CircleFit> fit_circle(const std::vector<Eigen::Vector2d>& points);

}  // namespace slamm
