#include "engine/stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/error.h"
#include "engine/image.h"
#include "engine/kernel.h"
#include "engine/texel_view.h"

namespace slamm::engine {
namespace {

constexpr VkPipelineStageFlags kWorkStages =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;

std::uint32_t ceil_div(std::uint64_t a, std::uint64_t b) {
  return static_cast<std::uint32_t>((a + b - 1) / b);
}

VkBufferImageCopy whole_image(const Image& image) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.width(), image.height(), 1};
  return region;
}

void check_args(const Context& context, const Kernel& kernel, std::initializer_list<Arg> args) {
  const auto& bindings = kernel.bindings();
  if (args.size() != bindings.size()) {
    throw Error(fmt::format("kernel {}: {} arguments given, {} bindings declared", kernel.name(),
                            args.size(), bindings.size()));
  }
  std::size_t i = 0;
  for (const auto& a : args) {
    const BindingType kind = bindings[i];
    const bool texel = kind == BindingType::StorageTexelBuffer;
    const bool image = kind == BindingType::StorageImage;
    const char* wanted = image ? "an image" : texel ? "a texel view" : "a buffer";
    if (image != (a.image != nullptr) || texel != (a.texels != nullptr)) {
      throw Error(fmt::format("kernel {}: argument {} must be {}", kernel.name(), i, wanted));
    }
    if (a.buffer) {
      const VkDeviceSize range = a.range == VK_WHOLE_SIZE ? a.buffer->size() - a.offset : a.range;
      if (range > context.info().max_storage_buffer_range) {
        throw UnsupportedError(fmt::format(
            "kernel {}: buffer '{}' binds {} MiB, beyond maxStorageBufferRange ({} MiB); pass "
            "its device address instead",
            kernel.name(), a.buffer->name(), range >> 20,
            context.info().max_storage_buffer_range >> 20));
      }
    }
    ++i;
  }
}

}  // namespace

Groups groups_for_count(std::uint64_t count, std::uint32_t local, std::uint32_t max_x) {
  const std::uint64_t groups = (count + local - 1) / local;
  if (groups <= max_x) return {static_cast<std::uint32_t>(std::max<std::uint64_t>(groups, 1)), 1, 1};
  return {max_x, ceil_div(groups, max_x), 1};
}

Stream::Stream(Context& context, std::uint32_t max_timing_scopes)
    : context_(context), timeline_(context), timestamps_(context, max_timing_scopes) {
  const VkDevice device = context.device();
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = context.queue_family();
  SLAMM_VK(vkCreateCommandPool(device, &pool, nullptr, pool_.receive(device)), "stream");
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  SLAMM_VK(vkAllocateCommandBuffers(device, &alloc, &cmd_), "stream");
  push_descriptor_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device, "vkCmdPushDescriptorSetKHR"));
  if (push_descriptor_ == nullptr) throw UnsupportedError("vkCmdPushDescriptorSetKHR not found");
}

Stream::~Stream() {
  // The command buffer must not be in flight when its pool is destroyed.
  if (submitted_ > 0) timeline_.wait(submitted_);
}

void Stream::require_recording(const char* what) const {
  if (!recording_) throw Error(fmt::format("stream: {} outside begin()/submit()", what));
}

void Stream::begin() {
  if (recording_) throw Error("stream: begin() while already recording");
  if (submitted_ > 0) timeline_.wait(submitted_);
  SLAMM_VK(vkResetCommandBuffer(cmd_, 0), "stream");
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SLAMM_VK(vkBeginCommandBuffer(cmd_, &info), "stream");
  timestamps_.reset(cmd_);
  recording_ = true;
}

Groups Stream::grid_2d(const Kernel& kernel, std::uint32_t width, std::uint32_t height) const {
  const auto& local = kernel.local_size();
  return {ceil_div(width, local[0]), ceil_div(height, local[1]), 1};
}

void Stream::bind(const Kernel& kernel, std::initializer_list<Arg> args, const void* push,
                  std::size_t push_size) {
  check_args(context_, kernel, args);
  if (push_size != kernel.push_constant_size()) {
    throw Error(fmt::format("kernel {}: push constants of {} bytes given, {} declared",
                            kernel.name(), push_size, kernel.push_constant_size()));
  }
  std::vector<VkDescriptorBufferInfo> buffer_infos(args.size());
  std::vector<VkDescriptorImageInfo> image_infos(args.size());
  std::vector<VkBufferView> texel_views(args.size());
  std::vector<VkWriteDescriptorSet> writes;
  std::uint32_t binding = 0;
  for (const auto& a : args) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = descriptor_type(kernel.bindings()[binding]);
    if (a.image) {
      image_infos[binding] = {VK_NULL_HANDLE, a.image->view(), VK_IMAGE_LAYOUT_GENERAL};
      w.pImageInfo = &image_infos[binding];
    } else if (a.texels) {
      texel_views[binding] = a.texels->handle();
      w.pTexelBufferView = &texel_views[binding];
    } else {
      buffer_infos[binding] = {a.buffer->handle(), a.offset, a.range};
      w.pBufferInfo = &buffer_infos[binding];
    }
    writes.push_back(w);
    ++binding;
  }
  vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline());
  if (!writes.empty()) {
    push_descriptor_(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout(), 0,
                     static_cast<std::uint32_t>(writes.size()), writes.data());
  }
  if (push_size > 0) {
    vkCmdPushConstants(cmd_, kernel.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<std::uint32_t>(push_size), push);
  }
}

void Stream::dispatch(const Kernel& kernel, std::initializer_list<Arg> args, const void* push,
                      std::size_t push_size, Groups groups) {
  require_recording("dispatch");
  const auto& limit = context_.info().max_workgroup_count;
  for (std::size_t i = 0; i < 3; ++i) {
    if (groups[i] == 0 || groups[i] > limit[i]) {
      throw UnsupportedError(fmt::format("kernel {}: {} workgroups in dimension {} (limit {})",
                                         kernel.name(), groups[i], i, limit[i]));
    }
  }
  bind(kernel, args, push, push_size);
  vkCmdDispatch(cmd_, groups[0], groups[1], groups[2]);
}

void Stream::dispatch_indirect(const Kernel& kernel, std::initializer_list<Arg> args, const void* push,
                               std::size_t push_size, const Buffer& groups, VkDeviceSize offset) {
  require_recording("dispatch");
  if (offset % 4 != 0 || offset + 12 > groups.size()) {
    throw Error(fmt::format("kernel {}: indirect arguments at {} in '{}' are out of range or unaligned",
                            kernel.name(), offset, groups.name()));
  }
  bind(kernel, args, push, push_size);
  vkCmdDispatchIndirect(cmd_, groups.handle(), offset);
}

void Stream::copy(const Buffer& src, const Buffer& dst, VkDeviceSize size, VkDeviceSize src_offset,
                  VkDeviceSize dst_offset) {
  require_recording("copy");
  if (size == VK_WHOLE_SIZE) size = std::min(src.size() - src_offset, dst.size() - dst_offset);
  if (src_offset + size > src.size() || dst_offset + size > dst.size()) {
    throw Error(fmt::format("copy of {} bytes from '{}' to '{}' is out of range", size, src.name(),
                            dst.name()));
  }
  const VkBufferCopy region{src_offset, dst_offset, size};
  vkCmdCopyBuffer(cmd_, src.handle(), dst.handle(), 1, &region);
}

void Stream::copy(const Buffer& src, const Image& dst) {
  require_recording("copy");
  if (src.size() < VkDeviceSize{dst.width()} * dst.height() * dst.texel_size()) {
    throw Error(fmt::format("buffer '{}' is smaller than image '{}'", src.name(), dst.name()));
  }
  const auto region = whole_image(dst);
  vkCmdCopyBufferToImage(cmd_, src.handle(), dst.handle(), VK_IMAGE_LAYOUT_GENERAL, 1, &region);
}

void Stream::copy(const Image& src, const Buffer& dst) {
  require_recording("copy");
  if (dst.size() < VkDeviceSize{src.width()} * src.height() * src.texel_size()) {
    throw Error(fmt::format("buffer '{}' is smaller than image '{}'", dst.name(), src.name()));
  }
  const auto region = whole_image(src);
  vkCmdCopyImageToBuffer(cmd_, src.handle(), VK_IMAGE_LAYOUT_GENERAL, dst.handle(), 1, &region);
}

void Stream::fill(const Buffer& dst, std::uint32_t word, VkDeviceSize offset, VkDeviceSize size) {
  require_recording("fill");
  vkCmdFillBuffer(cmd_, dst.handle(), offset, size, word);
}

void Stream::prepare(const Image& image) {
  require_recording("prepare");
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                    VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image.handle();
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, kWorkStages, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
}

void Stream::barrier() {
  require_recording("barrier");
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                    VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
                    VK_ACCESS_UNIFORM_READ_BIT | VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
  vkCmdPipelineBarrier(cmd_, kWorkStages, kWorkStages | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, 0, 1, &b,
                       0, nullptr, 0, nullptr);
}

void Stream::begin_timing(std::string name) {
  require_recording("timing");
  timestamps_.begin(cmd_, std::move(name));
}

void Stream::end_timing() {
  require_recording("timing");
  timestamps_.end(cmd_);
}

void Stream::wait_for(const TimelineSemaphore& timeline, std::uint64_t value) {
  waits_.emplace_back(timeline.handle(), value);
}

std::uint64_t Stream::submit() {
  require_recording("submit");
  if (timestamps_.open()) throw Error("stream: submit() with a timing scope still open");
  // Make every device write visible to the host once the timeline value is reached.
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd_, kWorkStages, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr,
                       0, nullptr);
  SLAMM_VK(vkEndCommandBuffer(cmd_), "stream");
  recording_ = false;

  const std::uint64_t signal = submitted_ + 1;
  std::vector<VkSemaphore> wait_semaphores;
  std::vector<std::uint64_t> wait_values;
  std::vector<VkPipelineStageFlags> wait_stages;
  for (const auto& [semaphore, value] : waits_) {
    wait_semaphores.push_back(semaphore);
    wait_values.push_back(value);
    wait_stages.push_back(kWorkStages);
  }
  const VkSemaphore signal_semaphore = timeline_.handle();
  VkTimelineSemaphoreSubmitInfo timeline{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
  timeline.waitSemaphoreValueCount = static_cast<std::uint32_t>(wait_values.size());
  timeline.pWaitSemaphoreValues = wait_values.data();
  timeline.signalSemaphoreValueCount = 1;
  timeline.pSignalSemaphoreValues = &signal;
  VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO, &timeline};
  info.waitSemaphoreCount = static_cast<std::uint32_t>(wait_semaphores.size());
  info.pWaitSemaphores = wait_semaphores.data();
  info.pWaitDstStageMask = wait_stages.data();
  info.commandBufferCount = 1;
  info.pCommandBuffers = &cmd_;
  info.signalSemaphoreCount = 1;
  info.pSignalSemaphores = &signal_semaphore;
  {
    const std::lock_guard lock(context_.queue_mutex());
    SLAMM_VK(vkQueueSubmit(context_.queue(), 1, &info, VK_NULL_HANDLE), "stream submit");
  }
  waits_.clear();
  submitted_ = signal;
  context_.throw_if_validation_errors();
  return signal;
}

void Stream::wait() {
  if (submitted_ == 0) return;
  timeline_.wait(submitted_);
  context_.throw_if_validation_errors();
  timings_ = timestamps_.read();
}

}  // namespace slamm::engine
