// The figure of one candidate's motion verification (the paper's Fig. 11 kind): the live frame
// with the motion new since its manipulation began (red), all of Gamma's contours (yellow) and
// the candidate's footprint (green when verified, red when rejected).
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "host/verify/motion_contours.h"

namespace slamm {

struct RunFigure {
  cv::Mat3b live;
  cv::Mat1b fresh;  // motion new in this window
  MotionSegmentation motion;
  std::optional<cv::Mat1b> footprint;
  int frame = 0;
};

cv::Mat3b draw_run_figure(const RunFigure& figure, const std::string& verdict);

}  // namespace slamm
