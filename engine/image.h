// A 2D storage image in device-local memory, for kernels that want image addressing
// (imageLoad/imageStore). It lives in VK_IMAGE_LAYOUT_GENERAL after Stream::prepare(), which
// serves storage access and copies alike; data moves in and out through buffers.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "engine/device_handle.h"

namespace slamm::engine {

class Context;

class Image {
 public:
  Image(Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
        std::string name);

  VkImage handle() const noexcept { return image_.get(); }
  VkImageView view() const noexcept { return view_.get(); }
  VkFormat format() const noexcept { return format_; }
  std::uint32_t width() const noexcept { return width_; }
  std::uint32_t height() const noexcept { return height_; }
  const std::string& name() const noexcept { return name_; }
  // Bytes per texel of the formats slamm uses (R32F, RG32F, RGBA32F, R32UI, RGBA8).
  std::uint32_t texel_size() const;

 private:
  // Destroyed in reverse order: view, image, memory.
  MemoryHandle memory_;
  ImageHandle image_;
  ImageViewHandle view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::string name_;
};

}  // namespace slamm::engine
