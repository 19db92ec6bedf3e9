#include "host/io/preview_images.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace slamm::io {
namespace {

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

}  // namespace

cv::Mat depth_preview(const Image<float>& depth, float near, float far) {
  cv::Mat gray(depth.height, depth.width, CV_8UC1);
  cv::Mat invalid(depth.height, depth.width, CV_8UC1);
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const float d = depth.at(x, y);
      gray.at<std::uint8_t>(y, x) = to_byte((d - near) / (far - near));
      invalid.at<std::uint8_t>(y, x) = d > 0.0f ? 0 : 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(gray, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), invalid);
  return colour;
}

cv::Mat normal_preview(const Image<glm::vec4>& normal) {
  cv::Mat out(normal.height, normal.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int y = 0; y < normal.height; ++y) {
    for (int x = 0; x < normal.width; ++x) {
      const glm::vec4 n = normal.at(x, y);
      if (n.w <= 0.0f) continue;
      out.at<cv::Vec3b>(y, x) = {to_byte(0.5f * (n.z + 1)), to_byte(0.5f * (n.y + 1)),
                                 to_byte(0.5f * (n.x + 1))};  // BGR
    }
  }
  return out;
}

cv::Mat intensity_preview(const Image<float>& intensity) {
  cv::Mat out(intensity.height, intensity.width, CV_8UC1);
  for (int y = 0; y < intensity.height; ++y) {
    for (int x = 0; x < intensity.width; ++x) out.at<std::uint8_t>(y, x) = to_byte(intensity.at(x, y));
  }
  return out;
}

}  // namespace slamm::io
