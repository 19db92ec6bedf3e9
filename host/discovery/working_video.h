// The video as the spatio-temporal segmentations see it: downsampled by an integer factor
// (a 640x480 video at factor 4 is 19200 graph nodes per frame instead of 307200), in CIE Lab
// (distances in it follow perceived colour differences), with metric depth and backward flow.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct WorkingVideo {
  int factor = 1;
  int width = 0, height = 0, frames = 0;
  std::vector<cv::Mat3f> lab;    // L in [0, 100], a and b in about [-127, 127]
  std::vector<cv::Mat1f> depth;  // metres, 0 invalid
  std::vector<cv::Mat2f> flow;   // backward_flow() of the working frames; flow[0] empty

  int nodes() const { return width * height * frames; }
  int node(int x, int y, int t) const { return (t * height + y) * width + x; }
};

// Colour by area averaging (cv::INTER_AREA), optionally Gaussian-smoothed first (sigma in full
// resolution pixels, 0 = none); depth by the nearest full-resolution sample at each working
// pixel's centre, because averaging across a depth edge invents surfaces that are not there.
// Throws std::invalid_argument when factor < 1 or the video is smaller than the factor.
WorkingVideo make_working_video(const DiscoveryVideo& video, int factor, double smoothing_sigma = 0);

}  // namespace slamm::discovery
