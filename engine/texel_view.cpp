#include "engine/texel_view.h"

#include <fmt/format.h>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/error.h"

namespace slamm::engine {
VkDeviceSize TexelView::texel_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SFLOAT:
      return 4;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return 16;
    default:
      return 0;
  }
}

TexelView::TexelView(Context& context, const Buffer& buffer, VkFormat format, VkDeviceSize first,
                     VkDeviceSize count)
    : count_(count) {
  const VkDeviceSize bytes = texel_bytes(format);
  if (bytes == 0) {
    throw UnsupportedError(fmt::format("texel view of '{}': format {} is not one slamm uses",
                                       buffer.name(), static_cast<int>(format)));
  }
  const auto& info = context.info();
  if (count == 0 || count > info.max_texel_buffer_elements) {
    throw UnsupportedError(fmt::format(
        "texel view of '{}': {} texels, the device views 1 to {} (maxTexelBufferElements)",
        buffer.name(), count, info.max_texel_buffer_elements));
  }
  const VkDeviceSize offset = first * bytes;
  if (offset + count * bytes > buffer.size()) {
    throw Error(fmt::format("texel view of '{}': texels {}..{} lie beyond its {} bytes", buffer.name(),
                            first, first + count, buffer.size()));
  }
  if (offset % info.min_texel_buffer_offset_alignment != 0) {
    throw Error(fmt::format("texel view of '{}': offset {} is not a multiple of {} "
                            "(minTexelBufferOffsetAlignment)",
                            buffer.name(), offset, info.min_texel_buffer_offset_alignment));
  }
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), format, &props);
  if ((props.bufferFeatures & VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT) == 0) {
    throw UnsupportedError(fmt::format("texel view of '{}': {} cannot view format {} as texels",
                                       buffer.name(), info.name, static_cast<int>(format)));
  }
  const VkDevice device = context.device();
  VkBufferViewCreateInfo create{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  create.buffer = buffer.handle();
  create.format = format;
  create.offset = offset;
  create.range = count * bytes;
  SLAMM_VK(vkCreateBufferView(device, &create, nullptr, view_.receive(device)), buffer.name());
}

}  // namespace slamm::engine
