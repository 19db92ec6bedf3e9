#include "host/discovery/video_segmentation.h"

#include <stdexcept>
#include <string>

namespace slamm::discovery {

void check_video(const DiscoveryVideo& video) {
  if (video.frames.empty()) throw std::invalid_argument("discovery video has no frames");
  for (std::size_t i = 0; i < video.frames.size(); ++i) {
    const DiscoveryFrame& f = video.frames[i];
    if (f.bgr.cols != video.K.width || f.bgr.rows != video.K.height || f.depth.cols != video.K.width ||
        f.depth.rows != video.K.height)
      throw std::invalid_argument("discovery frame " + std::to_string(i) + " is not " +
                                  std::to_string(video.K.width) + "x" + std::to_string(video.K.height));
  }
}

void check_labels(const DiscoveryVideo& video, const LabelVideo& labels) {
  if (labels.size() != video.frames.size())
    throw std::invalid_argument("label video has " + std::to_string(labels.size()) + " frames, the video " +
                                std::to_string(video.frames.size()));
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i].cols != video.K.width || labels[i].rows != video.K.height)
      throw std::invalid_argument("label map " + std::to_string(i) + " does not match its frame's size");
}

}  // namespace slamm::discovery
