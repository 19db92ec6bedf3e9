// The appearance-discovery methods by name, so that `slamm discover --method NAME`, benchmarks
// and tests run them alike: each turns a DiscoveryVideo into a LabelVideo with its default
// parameters. Order = the order `all` runs them in.
#pragma once

#include <string>
#include <vector>

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct SegmentationMethod {
  std::string name;   // as on the command line and in the outputs
  std::string alias;  // the name for it (ssc, egbis), also accepted; may be empty
  std::string title;
  LabelVideo (*run)(const DiscoveryVideo&) = nullptr;
};

const std::vector<SegmentationMethod>& segmentation_methods();

// The method called `name` (or its alias); throws std::invalid_argument naming the known ones.
const SegmentationMethod& find_method(const std::string& name);

// Runs the method; throws std::invalid_argument when the name is unknown, and checks its output
// against the video (check_labels).
LabelVideo segment_video(const std::string& method, const DiscoveryVideo& video);

}  // namespace slamm::discovery
