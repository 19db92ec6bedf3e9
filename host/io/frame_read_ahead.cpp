#include "host/io/frame_read_ahead.h"

#include <fmt/format.h>

#include <stdexcept>

namespace slamm::io {

FrameReadAhead::FrameReadAhead(const RgbdDataset& dataset, std::size_t begin, std::size_t end)
    : dataset_(dataset), next_(begin), end_(end) {
  read(next_);
}

void FrameReadAhead::read(std::size_t i) {
  if (i < end_) ahead_ = std::async(std::launch::async, [this, i] { return dataset_.load(i); });
}

RgbdFrame FrameReadAhead::next() {
  if (next_ >= end_) throw std::out_of_range(fmt::format("FrameReadAhead: no frame {} (the range ends at {})", next_, end_));
  RgbdFrame frame = ahead_.get();
  read(++next_);
  return frame;
}

}  // namespace slamm::io
