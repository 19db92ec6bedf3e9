#include "engine/timestamps.h"

#include <fmt/format.h>

#include "engine/context.h"
#include "engine/error.h"

namespace slamm::engine {

TimestampQueries::TimestampQueries(Context& context, std::uint32_t max_scopes)
    : device_(context.device()),
      capacity_(max_scopes),
      valid_bits_(context.timestamp_valid_bits()),
      period_ns_(static_cast<double>(context.info().timestamp_period_ns)) {
  if (!supported() || max_scopes == 0) return;
  VkQueryPoolCreateInfo create{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  create.queryType = VK_QUERY_TYPE_TIMESTAMP;
  create.queryCount = 2 * max_scopes;
  SLAMM_VK(vkCreateQueryPool(device_, &create, nullptr, pool_.receive(device_)), "timestamps");
}

void TimestampQueries::reset(VkCommandBuffer cmd) {
  names_.clear();
  open_ = false;
  if (pool_) vkCmdResetQueryPool(cmd, pool_.get(), 0, 2 * capacity_);
}

void TimestampQueries::begin(VkCommandBuffer cmd, std::string name) {
  if (open_) throw Error(fmt::format("timing scope '{}' opened inside '{}'", name, names_.back()));
  if (names_.size() >= capacity_) {
    throw Error(fmt::format("timing scope '{}': more than {} scopes in one stream", name, capacity_));
  }
  names_.push_back(std::move(name));
  open_ = true;
  // ALL_COMMANDS: the stamp is taken once everything recorded before it has finished.
  if (pool_) {
    const auto q = static_cast<std::uint32_t>(2 * (names_.size() - 1));
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, pool_.get(), q);
  }
}

void TimestampQueries::end(VkCommandBuffer cmd) {
  if (!open_) throw Error("timing scope closed without being opened");
  open_ = false;
  if (pool_) {
    const auto q = static_cast<std::uint32_t>(2 * names_.size() - 1);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, pool_.get(), q);
  }
}

std::vector<GpuTiming> TimestampQueries::read() const {
  std::vector<GpuTiming> out;
  if (!pool_ || names_.empty()) return out;
  const auto n = static_cast<std::uint32_t>(2 * names_.size());
  std::vector<std::uint64_t> ticks(n);
  SLAMM_VK(vkGetQueryPoolResults(device_, pool_.get(), 0, n, n * sizeof(std::uint64_t),
                                 ticks.data(), sizeof(std::uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
           "timestamps");
  const std::uint64_t mask = valid_bits_ >= 64 ? ~0ull : ((1ull << valid_bits_) - 1);
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const std::uint64_t delta = ((ticks[2 * i + 1] & mask) - (ticks[2 * i] & mask)) & mask;
    out.push_back({names_[i], static_cast<double>(delta) * period_ns_ * 1e-6});
  }
  return out;
}

}  // namespace slamm::engine
