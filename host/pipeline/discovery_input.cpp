#include "host/pipeline/discovery_input.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "host/core/input_error.h"
#include "host/io/image_io.h"

namespace slamm {
namespace {

void check_range(const io::RgbdDataset& dataset, const FrameRange& r) {
  // D is spatio-temporal: one frame has no motion to use, and the evaluation compares the methods
  // over frames.
  if (dataset.size() < 2)
    throw InputError(dataset.path(), fmt::format("the data set has {} frame(s); discovery needs at least 2",
                                                 dataset.size()));
  if (r.count < 2) throw InputError(dataset.path(), "--frames must be at least 2");
  if (r.stride == 0) throw InputError(dataset.path(), "--stride must be at least 1");
  const std::size_t last = r.first + (r.count - 1) * r.stride;
  if (last >= dataset.size())
    throw InputError(dataset.path(), fmt::format("--frames {} --first {} --stride {} needs frame index {}, but the "
                                                 "data set has {} frames",
                                                 r.count, r.first, r.stride, last, dataset.size()));
}

discovery::DiscoveryFrame to_discovery_frame(const io::RgbdFrame& f, double depth_scale) {
  discovery::DiscoveryFrame d;
  d.depth.create(f.depth.height, f.depth.width);
  for (int y = 0; y < f.depth.height; ++y)
    for (int x = 0; x < f.depth.width; ++x) d.depth(y, x) = static_cast<float>(f.depth.at(x, y) * depth_scale);
  d.bgr = io::bgr_from_rgba(f.rgba);
  return d;
}

}  // namespace

discovery::DiscoveryFrame discovery_frame(const io::RgbdFrame& frame, double depth_scale, const Pose& T_wc) {
  discovery::DiscoveryFrame d = to_discovery_frame(frame, depth_scale);
  d.T_wc = T_wc;
  return d;
}

discovery::DiscoveryFrame discovery_frame(const SimFrame& frame, const Pose& T_wc) {
  const cv::Mat1f depth(frame.depth.height, frame.depth.width, const_cast<float*>(frame.depth.pixels.data()));
  return {io::bgr_from_rgba(frame.rgba), depth.clone(), T_wc};
}

std::filesystem::path mask_path(const io::RgbdDataset& dataset, const std::string& frame_id) {
  return dataset.path() / ("frame-" + frame_id + ".mask.png");
}

DiscoveryInput load_discovery_input(const io::RgbdDataset& dataset, const FrameRange& range) {
  check_range(dataset, range);
  DiscoveryInput in;
  in.video.K = dataset.intrinsics();
  std::vector<std::optional<Pose>> poses;
  for (std::size_t i = 0; i < range.count; ++i) {
    const io::RgbdFrame f = dataset.load(range.first + i * range.stride);
    in.video.frames.push_back(to_discovery_frame(f, dataset.depth_scale()));
    in.frame_ids.push_back(f.id);
    // A frame without depth (the support plane, the candidates' 3D shape and D's affinities need
    // it) never gets here: RgbdDataset::load rejects it, naming the depth file.
    poses.push_back(f.ground_truth);
  }
  in.ground_truth_poses = std::all_of(poses.begin(), poses.end(), [](const auto& p) { return p.has_value(); });
  if (in.ground_truth_poses)
    for (std::size_t i = 0; i < poses.size(); ++i) in.video.frames[i].T_wc = *poses[i];

  if (std::filesystem::exists(mask_path(dataset, in.frame_ids.front()))) {
    in.truth.emplace();
    for (const std::string& id : in.frame_ids) {
      const std::filesystem::path p = mask_path(dataset, id);
      if (!std::filesystem::exists(p)) throw InputError(p, "missing: the data set has masks for other frames");
      const Image<std::uint16_t> m = io::read_depth_png(p);
      if (m.width != in.video.K.width || m.height != in.video.K.height)
        throw InputError(p, fmt::format("mask is {}x{}, the frames are {}x{}", m.width, m.height, in.video.K.width,
                                        in.video.K.height));
      cv::Mat_<std::uint16_t> mask(m.height, m.width);
      std::copy(m.pixels.begin(), m.pixels.end(), mask.begin());
      in.truth->push_back(mask);
    }
  }
  discovery::check_video(in.video);
  return in;
}

}  // namespace slamm
