#include "engine/device_choice.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "engine/error.h"

namespace slamm::engine {
namespace {

int preference(DeviceType type) {
  switch (type) {
    case DeviceType::Discrete: return 0;
    case DeviceType::Integrated: return 1;
    case DeviceType::Virtual: return 2;
    case DeviceType::Cpu: return 3;
    case DeviceType::Other: return 4;
  }
  return 5;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::optional<std::size_t> parse_index(std::string_view s) {
  std::size_t value = 0;
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec != std::errc{} || ptr != end || s.empty()) return std::nullopt;
  return value;
}

}  // namespace

const char* device_type_name(DeviceType type) noexcept {
  switch (type) {
    case DeviceType::Discrete: return "discrete-gpu";
    case DeviceType::Integrated: return "integrated-gpu";
    case DeviceType::Virtual: return "virtual-gpu";
    case DeviceType::Cpu: return "cpu";
    case DeviceType::Other: return "other";
  }
  return "other";
}

std::string list_devices_inline(std::span<const DeviceSummary> devices) {
  std::string out;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    if (i) out += "; ";
    out += fmt::format("{}: {} [{}]", i, devices[i].name, device_type_name(devices[i].type));
  }
  return out;
}

std::size_t choose_device(std::span<const DeviceSummary> devices,
                          std::optional<std::string_view> selector) {
  if (devices.empty()) {
    throw NoDeviceError(
        "no Vulkan device found; install a driver, e.g. lavapipe: apt-get install "
        "mesa-vulkan-drivers");
  }
  if (!selector || selector->empty()) {
    const auto best = std::min_element(devices.begin(), devices.end(), [](auto& a, auto& b) {
      return preference(a.type) < preference(b.type);
    });
    return static_cast<std::size_t>(best - devices.begin());
  }
  if (const auto index = parse_index(*selector)) {
    if (*index < devices.size()) return *index;
    throw NoDeviceError(fmt::format("SLAMM_DEVICE={}: no device with that index; devices are: {}",
                                    *selector, list_devices_inline(devices)));
  }
  const auto needle = lower(*selector);
  for (std::size_t i = 0; i < devices.size(); ++i) {
    if (lower(devices[i].name).find(needle) != std::string::npos) return i;
  }
  throw NoDeviceError(fmt::format("SLAMM_DEVICE={}: no device name contains it; devices are: {}",
                                  *selector, list_devices_inline(devices)));
}

}  // namespace slamm::engine
