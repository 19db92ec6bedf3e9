#include "host/discovery/optical_flow.h"

#include <opencv2/video/tracking.hpp>

namespace slamm::discovery {

std::vector<cv::Mat2f> backward_flow(const std::vector<cv::Mat1b>& gray) {
  std::vector<cv::Mat2f> flow(gray.size());
  if (gray.size() < 2) return flow;
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  // Small working frames (D runs at a quarter of 640x480) leave DIS few pyramid levels; its
  // default patch of 8 pixels is kept, and the coarsest level is chosen by DIS itself.
  for (std::size_t t = 1; t < gray.size(); ++t) {
    cv::Mat f;
    dis->calc(gray[t], gray[t - 1], f);  // I_t(x) ~ I_{t-1}(x + flow(x))
    flow[t] = f;
  }
  return flow;
}

}  // namespace slamm::discovery
