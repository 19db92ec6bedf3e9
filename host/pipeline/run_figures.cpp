#include "host/pipeline/run_figures.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace slamm {

cv::Mat3b draw_run_figure(const RunFigure& f, const std::string& verdict) {
  cv::Mat3b out = f.live.clone();
  cv::Mat3b red(out.size(), cv::Vec3b(0, 0, 255));
  cv::Mat3b blended;
  cv::addWeighted(out, 0.45, red, 0.55, 0.0, blended);
  blended.copyTo(out, f.fresh);
  std::vector<std::vector<cv::Point>> contours;
  for (const MotionRegion& r : f.motion.regions) contours.push_back(r.contour);
  cv::polylines(out, contours, true, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  const cv::Scalar box_colour = verdict == "verified" ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 230);
  if (f.footprint) {
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(f.footprint->clone(), outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::polylines(out, outline, true, box_colour, 2, cv::LINE_AA);
  }
  cv::putText(out, fmt::format("frame {}: {}", f.frame, verdict), {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.7,
              box_colour, 2, cv::LINE_AA);
  return out;
}

}  // namespace slamm
