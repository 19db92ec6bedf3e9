#include "engine/transfer.h"

#include <fmt/format.h>

#include "engine/context.h"
#include "engine/error.h"
#include "engine/stream.h"

namespace slamm::engine {

void upload_bytes(Context& context, const Buffer& dst, std::span<const std::byte> bytes,
                  VkDeviceSize dst_offset) {
  if (bytes.empty()) return;
  if (dst_offset + bytes.size() > dst.size()) {
    throw Error(fmt::format("upload of {} bytes overflows buffer '{}' ({} bytes)", bytes.size(),
                            dst.name(), dst.size()));
  }
  Buffer staging(context, bytes.size(), MemoryIntent::Upload, dst.name() + " (staging)");
  std::memcpy(staging.mapped().data(), bytes.data(), bytes.size());
  staging.flush();
  Stream stream(context, 0);
  stream.begin();
  stream.copy(staging, dst, bytes.size(), 0, dst_offset);
  stream.submit_and_wait();
}

void download_bytes(Context& context, const Buffer& src, std::span<std::byte> bytes,
                    VkDeviceSize src_offset) {
  if (bytes.empty()) return;
  if (src_offset + bytes.size() > src.size()) {
    throw Error(fmt::format("download of {} bytes overflows buffer '{}' ({} bytes)", bytes.size(),
                            src.name(), src.size()));
  }
  Buffer staging(context, bytes.size(), MemoryIntent::Readback, src.name() + " (readback)");
  Stream stream(context, 0);
  stream.begin();
  stream.copy(src, staging, bytes.size(), src_offset, 0);
  stream.submit_and_wait();
  std::memcpy(bytes.data(), staging.mapped().data(), bytes.size());
}

}  // namespace slamm::engine
