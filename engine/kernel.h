// A compute kernel: one embedded SPIR-V module, its descriptor layout (set 0, bound with push
// descriptors so that no pools or sets need managing), a push-constant range and
// specialization constants. The workgroup size is itself specialised: shaders declare
// `layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;` and the host
// picks the size here, so dispatch sizes are always computed from the same numbers.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/device_handle.h"
#include "engine/spirv.h"

namespace slamm::engine {

class Context;

// StorageTexelBuffer binds a TexelView (engine/texel_view.h).
enum class BindingType { StorageBuffer, StorageImage, UniformBuffer, StorageTexelBuffer };

VkDescriptorType descriptor_type(BindingType t);

// The bindings of a kernel that reads `inputs` texel buffers, then writes `outputs` storage
// buffers (most map-to-map kernels; engine/texel_view.h says why inputs are texel buffers).
std::vector<BindingType> texel_inputs(std::size_t inputs, std::size_t outputs);

struct SpecConstant {
  std::uint32_t id;
  std::uint32_t bits;  // the 32-bit value (bool: 0/1; float: its bit pattern)
  static SpecConstant u32(std::uint32_t id, std::uint32_t v) { return {id, v}; }
  static SpecConstant i32(std::uint32_t id, std::int32_t v) {
    return {id, std::bit_cast<std::uint32_t>(v)};
  }
  static SpecConstant f32(std::uint32_t id, float v) {
    return {id, std::bit_cast<std::uint32_t>(v)};
  }
};

// Spec constant ids 0..2 are reserved for the workgroup size.
inline constexpr std::uint32_t kFirstUserSpecId = 3;

struct KernelDesc {
  const SpirvCode* code = nullptr;
  std::vector<BindingType> bindings;  // binding i of set 0
  std::uint32_t push_constant_size = 0;
  std::array<std::uint32_t, 3> local_size{64, 1, 1};
  std::vector<SpecConstant> specialization;  // ids >= kFirstUserSpecId
};

class Kernel {
 public:
  Kernel(Context& context, const KernelDesc& desc);

  const char* name() const noexcept { return name_; }
  VkPipeline pipeline() const noexcept { return pipeline_.get(); }
  VkPipelineLayout layout() const noexcept { return layout_.get(); }
  const std::vector<BindingType>& bindings() const noexcept { return bindings_; }
  std::uint32_t push_constant_size() const noexcept { return push_size_; }
  const std::array<std::uint32_t, 3>& local_size() const noexcept { return local_size_; }

 private:
  const char* name_ = "";
  ShaderModuleHandle module_;
  SetLayoutHandle set_layout_;
  PipelineLayoutHandle layout_;
  PipelineHandle pipeline_;
  std::vector<BindingType> bindings_;
  std::uint32_t push_size_ = 0;
  std::array<std::uint32_t, 3> local_size_{};
};

}  // namespace slamm::engine
