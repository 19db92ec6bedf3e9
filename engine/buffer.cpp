#include "engine/buffer.h"

#include <fmt/format.h>

#include <mutex>
#include <utility>
#include <vector>

#include "engine/context.h"
#include "engine/error.h"
#include "engine/texel_view.h"

namespace slamm::engine {
namespace {

VkBufferUsageFlags usage_for(bool device_address) {
  VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                             VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                             VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                             VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;
  if (device_address) usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  return usage;
}

// (required, preferred) memory property flags for an intent.
std::pair<VkMemoryPropertyFlags, VkMemoryPropertyFlags> memory_flags(MemoryIntent intent) {
  switch (intent) {
    case MemoryIntent::DeviceLocal:
      return {0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryIntent::Upload:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_COHERENT_BIT};
    case MemoryIntent::Readback:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
  }
  return {0, 0};
}

}  // namespace

struct Buffer::Views {
  struct Entry {
    VkFormat format;
    VkDeviceSize first, count;
    std::unique_ptr<TexelView> view;
  };
  std::mutex mutex;
  std::vector<Entry> entries;
};

Buffer::~Buffer() = default;
Buffer::Buffer(Buffer&&) noexcept = default;
Buffer& Buffer::operator=(Buffer&&) noexcept = default;

Buffer::Buffer(Context& context, VkDeviceSize size, MemoryIntent intent, std::string name)
    : context_(&context), size_(size), intent_(intent), name_(std::move(name)),
      views_(std::make_unique<Views>()) {
  const auto& info = context.info();
  if (size == 0) throw Error(fmt::format("buffer '{}': size must be positive", name_));
  const std::uint64_t cap =
      info.max_buffer_size ? info.max_buffer_size : info.max_memory_allocation_size;
  if (cap != 0 && size > cap) {
    throw UnsupportedError(fmt::format("buffer '{}' of {} MiB is larger than {} allows ({} MiB)",
                                       name_, size >> 20, info.name, cap >> 20));
  }
  const VkDevice device = context.device();
  const bool bda = info.buffer_device_address;
  VkBufferCreateInfo create{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  create.size = size;
  create.usage = usage_for(bda);
  create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  SLAMM_VK(vkCreateBuffer(device, &create, nullptr, buffer_.receive(device)), name_);

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(device, buffer_.get(), &req);
  const auto [required, preferred] = memory_flags(intent);
  const std::uint32_t type = context.find_memory_type(req.memoryTypeBits, required, preferred);
  coherent_ = (context.memory_type_flags(type) & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;

  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.pNext = bda ? &flags : nullptr;
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = type;
  SLAMM_VK(vkAllocateMemory(device, &alloc, nullptr, memory_.receive(device)), name_);
  SLAMM_VK(vkBindBufferMemory(device, buffer_.get(), memory_.get(), 0), name_);
  if (intent != MemoryIntent::DeviceLocal) {
    SLAMM_VK(vkMapMemory(device, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_), name_);
  }
  if (bda) {
    VkBufferDeviceAddressInfo address{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    address.buffer = buffer_.get();
    address_ = vkGetBufferDeviceAddress(device, &address);
  }
  context.throw_if_validation_errors();
}

std::span<std::byte> Buffer::mapped() const {
  if (mapped_ == nullptr) {
    throw Error(fmt::format("buffer '{}' is device-local and has no host mapping", name_));
  }
  if (!coherent_ && intent_ == MemoryIntent::Readback) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_.get();
    range.size = VK_WHOLE_SIZE;
    SLAMM_VK(vkInvalidateMappedMemoryRanges(context_->device(), 1, &range), name_);
  }
  return {static_cast<std::byte*>(mapped_), static_cast<std::size_t>(size_)};
}

const TexelView& Buffer::texels(VkFormat format, VkDeviceSize first, VkDeviceSize count) const {
  const std::lock_guard lock(views_->mutex);
  for (const auto& e : views_->entries) {
    if (e.format == format && e.first == first && e.count == count) return *e.view;
  }
  const VkDeviceSize texel = TexelView::texel_bytes(format);
  const VkDeviceSize whole = count != 0 ? count : (texel != 0 && size_ / texel > first ? size_ / texel - first : 0);
  auto view = std::make_unique<TexelView>(*context_, *this, format, first, whole);
  views_->entries.push_back({format, first, count, std::move(view)});
  return *views_->entries.back().view;
}

void Buffer::flush() const {
  if (coherent_ || mapped_ == nullptr) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_.get();
  range.size = VK_WHOLE_SIZE;
  SLAMM_VK(vkFlushMappedMemoryRanges(context_->device(), 1, &range), name_);
}

}  // namespace slamm::engine
