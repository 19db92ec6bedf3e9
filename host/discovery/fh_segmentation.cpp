#include "host/discovery/fh_segmentation.h"

#include <opencv2/ximgproc/segmentation.hpp>

#include <algorithm>
#include <cmath>

namespace slamm::discovery {

LabelVideo segment_fh(const DiscoveryVideo& video, const FhParams& params) {
  check_video(video);
  const double area = static_cast<double>(video.K.width) * static_cast<double>(video.K.height);
  const int min_size = std::max(1, static_cast<int>(std::lround(params.min_size_fraction * area)));
  const auto fh = cv::ximgproc::segmentation::createGraphSegmentation(params.sigma, params.k, min_size);
  LabelVideo labels;
  int offset = 0;  // each frame's ids start after the previous frame's
  for (const DiscoveryFrame& frame : video.frames) {
    cv::Mat segments;
    fh->processImage(frame.bgr, segments);  // CV_32S, 0..n-1
    cv::Mat1i ids = segments;
    double top = 0;
    cv::minMaxLoc(ids, nullptr, &top);
    ids += offset;
    offset += static_cast<int>(top) + 1;
    labels.push_back(ids);
  }
  return labels;
}

}  // namespace slamm::discovery
