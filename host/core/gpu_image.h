// Moving host Images to and from engine buffers (blocking; for tools, tests and set-up).
#pragma once

#include <span>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/transfer.h"
#include "host/core/image.h"

namespace slamm {

template <class T>
Image<T> download_image(engine::Context& context, const engine::Buffer& buffer, int width, int height) {
  Image<T> image(width, height);
  engine::download_bytes(context, buffer, std::as_writable_bytes(std::span<T>(image.pixels)));
  return image;
}

template <class T>
void upload_image(engine::Context& context, const engine::Buffer& buffer, const Image<T>& image) {
  engine::upload_bytes(context, buffer, std::as_bytes(std::span<const T>(image.pixels)));
}

}  // namespace slamm
