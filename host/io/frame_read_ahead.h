// Reads a data set's frames in order, each on a thread while the caller works on the one before:
// two frames in flight. Decoding a 640x480 colour and a 16-bit depth PNG takes tens of ms, time
// the caller's GPU work can hide where the device is not the CPU. On 2 cores with lavapipe,
// `slamm fuse` on 7-Scenes was within the machine's noise either way (session 30).
#pragma once

#include <cstddef>
#include <future>

#include "host/io/rgbd_dataset.h"

namespace slamm::io {

class FrameReadAhead {
 public:
  // Frames [begin, end) of `dataset`, which must outlive this; the first read starts here.
  FrameReadAhead(const RgbdDataset& dataset, std::size_t begin, std::size_t end);
  // Waits for a read in flight (its frame, or what it threw, is dropped).
  ~FrameReadAhead() = default;
  FrameReadAhead(const FrameReadAhead&) = delete;
  FrameReadAhead& operator=(const FrameReadAhead&) = delete;

  // The next frame, and the read of the one after starts. Throws what RgbdDataset::load threw
  // for it (an InputError naming the file), or std::out_of_range past `end`.
  RgbdFrame next();

 private:
  void read(std::size_t i);
  const RgbdDataset& dataset_;
  std::size_t next_, end_;
  std::future<RgbdFrame> ahead_;
};

}  // namespace slamm::io
