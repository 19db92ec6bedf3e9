// A command stream: records dispatches, copies, fills and barriers into one command buffer and
// submits it to the context's queue, signalling the stream's timeline semaphore. One stream has
// one submission in flight; begin() waits for it. Use two streams for two frames in flight,
// ordered with wait_for().
//
//   stream.begin();
//   stream.time("bilateral", [&] { stream.dispatch_2d(kernel, {in, out}, push, w, h); });
//   stream.barrier();
//   stream.submit_and_wait();
//   for (auto& t : stream.timings()) ...
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "engine/device_handle.h"
#include "engine/timeline.h"
#include "engine/timestamps.h"

namespace slamm::engine {

class Buffer;
class Context;
class Image;
class Kernel;
class TexelView;

// One descriptor argument of a dispatch: a buffer (optionally a byte range of it), an image or
// a texel view.
struct Arg {
  Arg(const Buffer& b, VkDeviceSize byte_offset = 0, VkDeviceSize byte_range = VK_WHOLE_SIZE)
      : buffer(&b), offset(byte_offset), range(byte_range) {}
  Arg(const Image& i) : image(&i) {}
  Arg(const TexelView& t) : texels(&t) {}
  const Buffer* buffer = nullptr;
  const Image* image = nullptr;
  const TexelView* texels = nullptr;
  VkDeviceSize offset = 0;
  VkDeviceSize range = VK_WHOLE_SIZE;
};

using Groups = std::array<std::uint32_t, 3>;

// Workgroups for `count` invocations of a 1-D kernel with `local` invocations per group. Grids
// beyond the 65535-group limit of dimension x spill into y; shaders recover the linear index
// with slamm_linear_index() from shaders/include/slamm_index.glsl.
Groups groups_for_count(std::uint64_t count, std::uint32_t local, std::uint32_t max_x = 65535);

class Stream {
 public:
  explicit Stream(Context& context, std::uint32_t max_timing_scopes = 64);
  ~Stream();
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;

  void begin();

  void dispatch(const Kernel& kernel, std::initializer_list<Arg> args, const void* push,
                std::size_t push_size, Groups groups);
  template <class Push>
  void dispatch(const Kernel& kernel, std::initializer_list<Arg> args, const Push& push,
                Groups groups) {
    dispatch(kernel, args, &push, sizeof(Push), groups);
  }
  // One invocation per pixel of a width x height grid.
  template <class Push>
  void dispatch_2d(const Kernel& kernel, std::initializer_list<Arg> args, const Push& push,
                   std::uint32_t width, std::uint32_t height) {
    dispatch(kernel, args, &push, sizeof(Push), grid_2d(kernel, width, height));
  }

  // Workgroup counts read on the GPU from `args` at `offset` (three uint32: x, y, z), written
  // by an earlier kernel (e.g. the number of bricks culling kept). Needs a barrier between.
  template <class Push>
  void dispatch_indirect(const Kernel& kernel, std::initializer_list<Arg> args, const Push& push,
                         const Buffer& groups, VkDeviceSize offset) {
    dispatch_indirect(kernel, args, &push, sizeof(Push), groups, offset);
  }
  void dispatch_indirect(const Kernel& kernel, std::initializer_list<Arg> args, const void* push,
                         std::size_t push_size, const Buffer& groups, VkDeviceSize offset);

  void copy(const Buffer& src, const Buffer& dst, VkDeviceSize size = VK_WHOLE_SIZE,
            VkDeviceSize src_offset = 0, VkDeviceSize dst_offset = 0);
  void copy(const Buffer& src, const Image& dst);
  void copy(const Image& src, const Buffer& dst);
  void fill(const Buffer& dst, std::uint32_t word, VkDeviceSize offset = 0,
            VkDeviceSize size = VK_WHOLE_SIZE);
  // Moves an image to the GENERAL layout (contents undefined) before its first use.
  void prepare(const Image& image);
  // Every compute/transfer write before it is visible to every compute/transfer access after.
  void barrier();

  // GPU time of the commands recorded inside fn, reported by timings() under `name`.
  template <class Fn>
  void time(std::string name, Fn&& fn) {
    begin_timing(std::move(name));
    fn();
    end_timing();
  }
  void begin_timing(std::string name);
  void end_timing();

  // The next submit waits (on the GPU) until `timeline` reaches `value`.
  void wait_for(const TimelineSemaphore& timeline, std::uint64_t value);

  // Ends recording and submits; returns the timeline value that marks completion.
  std::uint64_t submit();
  // Waits for the last submission, then reports validation errors and collects timings.
  void wait();
  void submit_and_wait() {
    submit();
    wait();
  }

  const TimelineSemaphore& timeline() const noexcept { return timeline_; }
  std::uint64_t last_submitted() const noexcept { return submitted_; }
  // The timed scopes of the last completed submission, in recording order.
  const std::vector<GpuTiming>& timings() const noexcept { return timings_; }

 private:
  Groups grid_2d(const Kernel& kernel, std::uint32_t width, std::uint32_t height) const;
  // Validates the arguments and binds pipeline, descriptors and push constants.
  void bind(const Kernel& kernel, std::initializer_list<Arg> args, const void* push, std::size_t push_size);
  void require_recording(const char* what) const;

  Context& context_;
  CommandPoolHandle pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  TimelineSemaphore timeline_;
  TimestampQueries timestamps_;
  PFN_vkCmdPushDescriptorSetKHR push_descriptor_ = nullptr;
  std::vector<std::pair<VkSemaphore, std::uint64_t>> waits_;
  std::vector<GpuTiming> timings_;
  std::uint64_t submitted_ = 0;
  bool recording_ = false;
};

}  // namespace slamm::engine
