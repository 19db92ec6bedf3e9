#include "host/discovery/segment_video.h"

#include <stdexcept>

#include "host/discovery/fh_segmentation.h"
#include "host/discovery/gbh.h"
#include "host/discovery/spectral_superpixels.h"

namespace slamm::discovery {

const std::vector<SegmentationMethod>& segmentation_methods() {
  // A method is registered by giving `run` a function of the video that uses its defaults.
  static const std::vector<SegmentationMethod> methods{
      {"spectral", "ssc", "spatio-temporal spectral superpixels (Ghafarianzadeh et al. 2014)", &spectral_discovery},
      {"fh", "egbis", "Felzenszwalb-Huttenlocher per frame (2004)",
       [](const DiscoveryVideo& v) { return segment_fh(v); }},
      {"gbh", "", "hierarchical graph-based video segmentation (Grundmann et al. 2010)", &gbh_discovery},
  };
  return methods;
}

const SegmentationMethod& find_method(const std::string& name) {
  std::string known;
  for (const SegmentationMethod& m : segmentation_methods()) {
    if (name == m.name || (!m.alias.empty() && name == m.alias)) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw std::invalid_argument("--method " + name + ": unknown method (known: " + known + ", all)");
}

LabelVideo segment_video(const std::string& method, const DiscoveryVideo& video) {
  const SegmentationMethod& m = find_method(method);
  LabelVideo labels = m.run(video);
  check_labels(video, labels);
  return labels;
}

}  // namespace slamm::discovery
