// `slamm devices`: every Vulkan device with the limits that matter for slamm's kernels.
#include <fmt/format.h>

#include "engine/context.h"
#include "engine/device_choice.h"
#include "host/app/commands.h"

namespace slamm::app {
namespace {

std::string mib(std::uint64_t bytes) { return fmt::format("{} MiB", bytes >> 20); }

void print_devices() {
  const auto devices = engine::list_devices();
  std::vector<engine::DeviceSummary> summaries;
  for (const auto& d : devices) summaries.push_back(d.summary());
  const std::size_t chosen = engine::choose_device(summaries, std::nullopt);
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const auto& d = devices[i];
    fmt::print("[{}] {}{}\n", i, d.name, i == chosen ? "  (default)" : "");
    fmt::print("    type                      {}\n", engine::device_type_name(d.type));
    fmt::print("    api version               {}\n", d.api_version_string());
    fmt::print("    maxStorageBufferRange     {} ({})\n", d.max_storage_buffer_range, mib(d.max_storage_buffer_range));
    fmt::print("    maxMemoryAllocationSize   {}\n", mib(d.max_memory_allocation_size));
    fmt::print("    max workgroup count       {} x {} x {}\n", d.max_workgroup_count[0],
               d.max_workgroup_count[1], d.max_workgroup_count[2]);
    fmt::print("    max workgroup size        {} x {} x {} ({} invocations)\n", d.max_workgroup_size[0],
               d.max_workgroup_size[1], d.max_workgroup_size[2], d.max_workgroup_invocations);
    fmt::print("    subgroup size             {}\n", d.subgroup_size);
    fmt::print("    shared memory             {} KiB\n", d.max_shared_memory >> 10);
    fmt::print("    push constants            {} bytes\n", d.max_push_constants);
    fmt::print("    buffer device address     {}\n", d.buffer_device_address ? "yes" : "no");
    fmt::print("    timestamp period          {} ns\n", d.timestamp_period_ns);
    for (std::size_t h = 0; h < d.heaps.size(); ++h) {
      fmt::print("    memory heap {}             {}{}\n", h, mib(d.heaps[h].size),
                 d.heaps[h].device_local ? " (device-local)" : "");
    }
  }
  fmt::print("Pick one with SLAMM_DEVICE=<index|name substring>.\n");
}

}  // namespace

void add_devices_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("devices", "List Vulkan devices and their compute limits");
  cmd->callback(print_devices);
}

}  // namespace slamm::app
