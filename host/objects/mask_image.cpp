#include "host/objects/mask_image.h"

namespace slamm::objects {

cv::Mat1b to_mat(const Image<std::uint32_t>& mask) {
  cv::Mat1b out(mask.height, mask.width);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) out(y, x) = mask.at(x, y) != 0 ? 255 : 0;
  }
  return out;
}

Image<std::uint32_t> from_mat(const cv::Mat1b& mask) {
  Image<std::uint32_t> out(mask.cols, mask.rows);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) out.at(x, y) = mask(y, x) != 0 ? 1u : 0u;
  }
  return out;
}

}  // namespace slamm::objects
