// A synthetic RGB-D video for the segmentation tests: a few uniformly coloured rectangles (with
// mild pixel noise) in front of a textured, slanted background plane, each moving by its own
// known shift per frame. The ground truth is exact by construction, and everything is drawn
// fresh from the rng, so the tests see new placements, colours and motions on every run.
#pragma once

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "host/discovery/video_segmentation.h"

namespace slamm::test {

struct MovingRectangles {
  discovery::DiscoveryVideo video;
  std::vector<std::vector<cv::Rect>> boxes;  // boxes[r][t]: rectangle r in frame t (inside the image)
};

// `count` rectangles of 5/24 to 3/8 of the height a side (50-90 pixels at 320x240) that do not overlap (with a 12-pixel gap) in any
// frame, colours at least 45 Lab units from each other and from the background's mean, depth
// 0.8-1.1 m against a background plane 1.4-1.8 m away; shifts of up to 3 pixels per frame.
MovingRectangles moving_rectangles(std::mt19937& rng, int frames, int count = 3, int width = 320, int height = 240);

// Per rectangle: the segment id covering most of its pixels over all frames, and the fractions
// of the rectangle's pixels (all frames) it covers and of the segment's pixels inside the
// rectangle; `worst_frame_coverage` is the lowest coverage by that id in any single frame, so
// that a segment which does not span all frames fails. With max_pieces > 1 the match may be a
// union: the next-largest overlapping segments join it (at most max_pieces in all) when at least
// `piece_precision` of each lies inside the rectangle; coverage and worst_frame_coverage are then
// the union's, precision the lowest of its pieces'.
struct RectangleMatch {
  int segment = -1;
  std::vector<int> pieces;  // segment first
  double coverage = 0, precision = 0, worst_frame_coverage = 0;
};
std::vector<RectangleMatch> match_rectangles(const MovingRectangles& scene, const discovery::LabelVideo& labels,
                                             int max_pieces = 1, double piece_precision = 0.8);

}  // namespace slamm::test
