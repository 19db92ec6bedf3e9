// Dense backward optical flow between consecutive frames: the temporal edges of the
// spatio-temporal graphs (D and GBH) follow it from each pixel at t to where it was at t-1.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace slamm::discovery {

// flow[t](y, x) = (u, v) such that pixel (x, y) of frame t shows what pixel (x+u, y+v) of frame
// t-1 shows; flow[0] is empty. OpenCV's DIS flow (Kroeger et al. 2016, medium preset): about
// as accurate as Farneback here and several times faster. Frames are 8-bit grey of one size.
std::vector<cv::Mat2f> backward_flow(const std::vector<cv::Mat1b>& gray);

}  // namespace slamm::discovery
