#include "host/discovery/working_video.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "host/discovery/optical_flow.h"

namespace slamm::discovery {

WorkingVideo make_working_video(const DiscoveryVideo& video, int factor, double smoothing_sigma) {
  check_video(video);
  if (factor < 1) throw std::invalid_argument("downsampling factor must be >= 1, got " + std::to_string(factor));
  WorkingVideo w;
  w.factor = factor;
  w.width = video.K.width / factor;
  w.height = video.K.height / factor;
  w.frames = static_cast<int>(video.frames.size());
  if (w.width < 2 || w.height < 2)
    throw std::invalid_argument("video of " + std::to_string(video.K.width) + "x" + std::to_string(video.K.height) +
                                " is too small for downsampling by " + std::to_string(factor));
  std::vector<cv::Mat1b> gray;
  for (const DiscoveryFrame& f : video.frames) {
    cv::Mat bgr = f.bgr;
    if (smoothing_sigma > 0) cv::GaussianBlur(f.bgr, bgr, cv::Size(), smoothing_sigma);
    cv::Mat small;
    if (factor == 1)
      small = bgr;
    else
      cv::resize(bgr, small, cv::Size(w.width, w.height), 0, 0, cv::INTER_AREA);
    cv::Mat1b g;
    cv::cvtColor(small, g, cv::COLOR_BGR2GRAY);
    gray.push_back(g);
    cv::Mat3f lab;
    small.convertTo(lab, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
    w.lab.push_back(lab);
    cv::Mat1f d(w.height, w.width);
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) d(y, x) = f.depth(y * factor + factor / 2, x * factor + factor / 2);
    w.depth.push_back(d);
  }
  w.flow = backward_flow(gray);
  return w;
}

}  // namespace slamm::discovery
