#include "engine/image.h"

#include <fmt/format.h>


#include "engine/context.h"
#include "engine/error.h"

namespace slamm::engine {

Image::Image(Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
             std::string name)
    : format_(format), width_(width), height_(height), name_(std::move(name)) {
  if (width == 0 || height == 0) {
    throw Error(fmt::format("image '{}': size {}x{} must be positive", name_, width, height));
  }
  (void)texel_size();  // rejects formats the engine does not know
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), format, &props);
  if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)) {
    throw UnsupportedError(fmt::format("image '{}': {} cannot store format {}", name_,
                                       context.info().name, static_cast<int>(format)));
  }
  const VkDevice device = context.device();
  VkImageCreateInfo create{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  create.imageType = VK_IMAGE_TYPE_2D;
  create.format = format;
  create.extent = {width, height, 1};
  create.mipLevels = 1;
  create.arrayLayers = 1;
  create.samples = VK_SAMPLE_COUNT_1_BIT;
  create.tiling = VK_IMAGE_TILING_OPTIMAL;
  create.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  SLAMM_VK(vkCreateImage(device, &create, nullptr, image_.receive(device)), name_);

  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(device, image_.get(), &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex =
      context.find_memory_type(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  SLAMM_VK(vkAllocateMemory(device, &alloc, nullptr, memory_.receive(device)), name_);
  SLAMM_VK(vkBindImageMemory(device, image_.get(), memory_.get(), 0), name_);

  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image_.get();
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  SLAMM_VK(vkCreateImageView(device, &view, nullptr, view_.receive(device)), name_);
  context.throw_if_validation_errors();
}

std::uint32_t Image::texel_size() const {
  switch (format_) {
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R8G8B8A8_UNORM:
      return 4;
    case VK_FORMAT_R32G32_SFLOAT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return 16;
    default:
      throw UnsupportedError(
          fmt::format("image '{}': format {} is not one slamm uses", name_, static_cast<int>(format_)));
  }
}

}  // namespace slamm::engine
