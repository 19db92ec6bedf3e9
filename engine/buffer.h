// A VkBuffer with its own memory, created by intent:
//   DeviceLocal - where kernels read and write; fastest for the GPU, maybe not host-visible.
//   Upload      - host-visible and persistently mapped; the host writes, the GPU reads/copies.
//   Readback    - host-visible (cached where possible) and mapped; the GPU writes, the host reads.
// Every buffer also has a device address (when the device supports it), which is how kernels
// reach buffers larger than maxStorageBufferRange (128 MiB on lavapipe).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "engine/device_handle.h"

namespace slamm::engine {

class Context;
class TexelView;

enum class MemoryIntent { DeviceLocal, Upload, Readback };

class Buffer {
 public:
  Buffer(Context& context, VkDeviceSize size, MemoryIntent intent, std::string name);
  ~Buffer();
  Buffer(Buffer&&) noexcept;
  Buffer& operator=(Buffer&&) noexcept;

  VkBuffer handle() const noexcept { return buffer_.get(); }
  VkDeviceSize size() const noexcept { return size_; }
  MemoryIntent intent() const noexcept { return intent_; }
  const std::string& name() const noexcept { return name_; }
  // 0 when the device has no bufferDeviceAddress.
  VkDeviceAddress device_address() const noexcept { return address_; }

  // Host access for Upload and Readback buffers (throws for DeviceLocal ones). Readback views
  // are made coherent with the GPU's writes first (the stream's wait has completed them).
  // const like a pointer: the view, not the bytes, belongs to the Buffer object.
  std::span<std::byte> mapped() const;
  template <class T>
  std::span<T> mapped_as() const {
    auto bytes = mapped();
    return {reinterpret_cast<T*>(bytes.data()), bytes.size() / sizeof(T)};
  }
  // Texels [first, first + count) read as `format` (count 0: to the end of the buffer), made on
  // first use and kept as long as the buffer, so that kernels can bind them as texel buffers
  // (engine/texel_view.h). Thread-safe.
  const TexelView& texels(VkFormat format, VkDeviceSize first = 0, VkDeviceSize count = 0) const;

  // Makes host writes visible to the device on non-coherent memory (a no-op on coherent).
  void flush() const;

 private:
  Context* context_ = nullptr;
  MemoryHandle memory_;  // declared before buffer_: the buffer is destroyed first
  BufferHandle buffer_;
  VkDeviceSize size_ = 0;
  VkDeviceAddress address_ = 0;
  MemoryIntent intent_ = MemoryIntent::DeviceLocal;
  bool coherent_ = true;
  void* mapped_ = nullptr;
  std::string name_;
  struct Views;
  std::unique_ptr<Views> views_;  // after buffer_: views are destroyed before the buffer
};

}  // namespace slamm::engine
