// Blocking host <-> device copies through a staging buffer, for set-up, tests and tools. Hot
// paths record their copies into their own streams instead.
#pragma once

#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "engine/buffer.h"

namespace slamm::engine {

class Context;

void upload_bytes(Context& context, const Buffer& dst, std::span<const std::byte> bytes,
                  VkDeviceSize dst_offset = 0);
void download_bytes(Context& context, const Buffer& src, std::span<std::byte> bytes,
                    VkDeviceSize src_offset = 0);

template <class T>
void upload(Context& context, const Buffer& dst, std::span<const T> values) {
  upload_bytes(context, dst, std::as_bytes(values));
}

template <class T>
std::vector<T> download(Context& context, const Buffer& src, std::size_t count) {
  std::vector<T> values(count);
  download_bytes(context, src, std::as_writable_bytes(std::span<T>(values)));
  return values;
}

}  // namespace slamm::engine
