// A typed view of a range of a Buffer (VkBufferView), bound as a storage texel buffer
// (`uimageBuffer` and the like: imageLoad / imageStore). Kernels reach the same words as
// through the buffer itself; what changes is the load path. On lavapipe (Mesa 22.3) a buffer or
// device-address load is a loop over the SIMD lanes with a branch each, while a texel load is
// one gather for all lanes: about half the cost per word. tests/engine/test_engine_gpu.cpp
// checks the contents; `slamm fuse` shows the cost in fusion and ray casting.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "engine/device_handle.h"

namespace slamm::engine {

class Buffer;
class Context;

class TexelView {
 public:
  // Texels [first, first + count) of `buffer` read as `format` (R32_UINT, R32_SFLOAT, ...).
  // Usually made through Buffer::texels(), which keeps it as long as the buffer.
  // Throws UnsupportedError beyond maxTexelBufferElements or for a format the device cannot
  // view, Error for a range outside the buffer or an offset off the device's alignment.
  TexelView(Context& context, const Buffer& buffer, VkFormat format, VkDeviceSize first,
            VkDeviceSize count);

  VkBufferView handle() const noexcept { return view_.get(); }
  VkDeviceSize count() const noexcept { return count_; }
  // Bytes per texel of the formats a view may have (those slamm's kernels read: R32_UINT,
  // R32_SFLOAT, R32G32B32A32_SFLOAT, which need no extended storage formats); 0 for any other.
  static VkDeviceSize texel_bytes(VkFormat format);

 private:
  BufferViewHandle view_;
  VkDeviceSize count_ = 0;
};

}  // namespace slamm::engine
