// A picture of one frame's discovery for a person to judge: every segment tinted in its own
// colour, the candidates tinted strongly and outlined with their contours and ids.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "host/discovery/candidates.h"

namespace slamm::discovery {

cv::Mat3b draw_overlay(const cv::Mat3b& bgr, const cv::Mat1i& labels, const std::vector<Candidate>& candidates,
                       std::size_t frame_index);

}  // namespace slamm::discovery
