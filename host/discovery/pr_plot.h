// The paper's Fig. 10 as a picture: per-frame pixel precision (top panel) and recall (bottom
// panel) of each discovery method, one curve per method, drawn with OpenCV (axes, ticks, axis
// labels, legend with the means). `slamm discover` writes it as OUT/pr.png.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace slamm::discovery {

struct PrCurve {
  std::string name;              // legend entry
  cv::Scalar colour;             // BGR
  std::vector<double> precision; // per frame, in [0, 1]
  std::vector<double> recall;    // per frame
};

// x_labels: one tick label per frame (the data set's frame ids); every curve has that many
// values. Throws std::invalid_argument on no curves, no frames or a curve of another length.
cv::Mat3b draw_pr_plot(const std::vector<PrCurve>& curves, const std::vector<std::string>& x_labels,
                       const std::string& title);

// The paper's colours: the proposed method red, Felzenszwalb-Huttenlocher green, GBH blue;
// others grey.
cv::Scalar method_colour(const std::string& method);

}  // namespace slamm::discovery
