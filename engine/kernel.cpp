#include "engine/kernel.h"

#include <fmt/format.h>


#include "engine/context.h"
#include "engine/error.h"

namespace slamm::engine {

VkDescriptorType descriptor_type(BindingType t) {
  switch (t) {
    case BindingType::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case BindingType::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    case BindingType::UniformBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case BindingType::StorageTexelBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
  }
  return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

std::vector<BindingType> texel_inputs(std::size_t inputs, std::size_t outputs) {
  std::vector<BindingType> bindings(inputs, BindingType::StorageTexelBuffer);
  bindings.resize(inputs + outputs, BindingType::StorageBuffer);
  return bindings;
}

namespace {

void check_desc(const Context& context, const KernelDesc& desc) {
  const auto& info = context.info();
  const char* name = desc.code->name;
  std::uint64_t invocations = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    if (desc.local_size[i] == 0 || desc.local_size[i] > info.max_workgroup_size[i]) {
      throw UnsupportedError(fmt::format("kernel {}: workgroup size {} in dimension {} exceeds {}",
                                         name, desc.local_size[i], i, info.max_workgroup_size[i]));
    }
    invocations *= desc.local_size[i];
  }
  if (invocations > info.max_workgroup_invocations) {
    throw UnsupportedError(fmt::format("kernel {}: {} invocations per workgroup exceed {}", name,
                                       invocations, info.max_workgroup_invocations));
  }
  if (desc.push_constant_size > info.max_push_constants || desc.push_constant_size % 4 != 0) {
    throw UnsupportedError(fmt::format("kernel {}: push constants of {} bytes (max {}, multiple of 4)",
                                       name, desc.push_constant_size, info.max_push_constants));
  }
  for (const auto& s : desc.specialization) {
    if (s.id < kFirstUserSpecId) {
      throw Error(fmt::format("kernel {}: specialization id {} is reserved for the workgroup size",
                              name, s.id));
    }
  }
}

}  // namespace

Kernel::Kernel(Context& context, const KernelDesc& desc)
    : name_(desc.code ? desc.code->name : ""),
      bindings_(desc.bindings),
      push_size_(desc.push_constant_size),
      local_size_(desc.local_size) {
  if (desc.code == nullptr || desc.code->word_count == 0) throw Error("kernel: no SPIR-V code");
  check_desc(context, desc);
  const VkDevice device = context.device();

  VkShaderModuleCreateInfo module{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module.codeSize = desc.code->word_count * sizeof(std::uint32_t);
  module.pCode = desc.code->words;
  SLAMM_VK(vkCreateShaderModule(device, &module, nullptr, module_.receive(device)), name_);

  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (std::uint32_t i = 0; i < desc.bindings.size(); ++i) {
    bindings.push_back(
        {i, descriptor_type(desc.bindings[i]), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  }
  VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  set.bindingCount = static_cast<std::uint32_t>(bindings.size());
  set.pBindings = bindings.data();
  SLAMM_VK(vkCreateDescriptorSetLayout(device, &set, nullptr, set_layout_.receive(device)), name_);

  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, desc.push_constant_size};
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &set_layout;
  layout.pushConstantRangeCount = desc.push_constant_size ? 1 : 0;
  layout.pPushConstantRanges = &push;
  SLAMM_VK(vkCreatePipelineLayout(device, &layout, nullptr, layout_.receive(device)), name_);

  // Ids 0..2: workgroup size; then the caller's constants. All are 32-bit.
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<std::uint32_t> values;
  const auto add = [&](std::uint32_t id, std::uint32_t bits) {
    entries.push_back({id, static_cast<std::uint32_t>(values.size() * 4), 4});
    values.push_back(bits);
  };
  for (std::uint32_t i = 0; i < 3; ++i) add(i, desc.local_size[i]);
  for (const auto& s : desc.specialization) add(s.id, s.bits);
  VkSpecializationInfo spec{};
  spec.mapEntryCount = static_cast<std::uint32_t>(entries.size());
  spec.pMapEntries = entries.data();
  spec.dataSize = values.size() * sizeof(std::uint32_t);
  spec.pData = values.data();

  VkComputePipelineCreateInfo pipeline{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipeline.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline.stage.module = module_.get();
  pipeline.stage.pName = "main";
  pipeline.stage.pSpecializationInfo = &spec;
  pipeline.layout = layout_.get();
  SLAMM_VK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline, nullptr,
                                    pipeline_.receive(device)),
           name_);
  context.throw_if_validation_errors();
}

}  // namespace slamm::engine
