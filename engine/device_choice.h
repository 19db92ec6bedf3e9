// Choosing one physical device among those the loader reports. Pure logic, no Vulkan calls,
// so that the rules are unit-tested without a GPU.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace slamm::engine {

enum class DeviceType { Discrete, Integrated, Virtual, Cpu, Other };

struct DeviceSummary {
  std::string name;
  DeviceType type = DeviceType::Other;
};

const char* device_type_name(DeviceType type) noexcept;

// With no selector: the first discrete GPU, else integrated, else virtual, else a CPU device
// (lavapipe). A selector is an index ("1") or a case-insensitive substring of the name
// ("llvmpipe", "nvidia"). Throws NoDeviceError listing the devices when nothing matches.
std::size_t choose_device(std::span<const DeviceSummary> devices,
                          std::optional<std::string_view> selector);

// "0: llvmpipe (LLVM 15.0.6, 256 bits) [cpu]; 1: ..." for error messages.
std::string list_devices_inline(std::span<const DeviceSummary> devices);

}  // namespace slamm::engine
