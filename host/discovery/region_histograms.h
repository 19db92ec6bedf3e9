// Per-region appearance descriptors of a labelled video: marginal Lab colour histograms (the
// superpixel merge of D and GBH's region graph) and optical-flow histograms (GBH). Marginal
// rather than joint histograms, as Grundmann et al.: a joint 3D histogram is far too sparse for
// regions of a few hundred pixels. Bins are filled by linear interpolation between the two
// nearest bin centres, so that a colour near a bin edge does not flip the distance.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace slamm::discovery {

// One histogram per region, all of one length, each normalised to sum 1 (0 for a region without
// samples), stored row by row: region r's histogram is data[r * bins .. (r+1) * bins).
struct RegionHistograms {
  int regions = 0, bins = 0;
  std::vector<float> data;

  const float* of(int region) const { return data.data() + static_cast<std::size_t>(region) * static_cast<std::size_t>(bins); }
  float* of(int region) { return data.data() + static_cast<std::size_t>(region) * static_cast<std::size_t>(bins); }
};

// L over [0, 100], a and b over [-128, 128], `bins_per_channel` bins each, concatenated
// (3 * bins_per_channel bins). labels[t] indexes lab[t] pixel by pixel; ids in [0, regions),
// negative ids are skipped.
RegionHistograms lab_histograms(const std::vector<cv::Mat3f>& lab, const std::vector<cv::Mat1i>& labels, int regions,
                                int bins_per_channel);

// Flow direction histograms (`bins` orientations over 360 degrees, one count per pixel) plus one
// bin for slow pixels (|flow| < still_px), so a region of static pixels has a histogram too.
// flow[t] may be empty (the first frame): its pixels are skipped.
RegionHistograms flow_histograms(const std::vector<cv::Mat2f>& flow, const std::vector<cv::Mat1i>& labels, int regions,
                                 int bins, float still_px = 0.5f);

// Histogram of region a+b from those of a and b weighted by their sizes (pixel counts).
void merge_histograms(RegionHistograms& h, int into, int from, double size_into, double size_from);

}  // namespace slamm::discovery
