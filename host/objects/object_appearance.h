// The 2D half of a verified object's model (paper section III-C; issue 6's G, L and H): its
// foreground and background colour histograms and its level set Phi. Per frame the 3D model's
// silhouette at the predicted pose initialises Phi (the paper carries Phi over by the predicted
// motion; the silhouette at the predicted pose is that, with the object's own shape), L evolves
// it inside the domain Omega by the pixel-wise posteriors, and H(Phi) bounds the pixels that E
// and F use: where the geometry cannot tell the object from a neighbour it touches, its colours
// can. After a frame is tracked, its pixels teach the histograms.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/objects/colour_histograms.h"
#include "host/objects/level_set.h"
#include "host/objects/level_set_kernels.h"
#include "host/objects/level_set_params.h"

namespace slamm::objects {

struct ObjectAppearanceConfig {
  // Phi starts at the predicted silhouette, a few pixels from the object's outline: a few
  // dozen iterations carry the front there (the convergence test grows a blob by 20 px in 300).
  int iterations = 30;
  float learning_rate = 0.1f;  // of each tracked frame's histograms
  LevelSetParams level_set;
};

class ObjectAppearance {
 public:
  ObjectAppearance(engine::Context& context, int width, int height, const ObjectAppearanceConfig& config = {});

  // Both histograms have pixels: segment() has something to go by.
  bool ready() const noexcept { return histograms_.foreground_area > 0 && histograms_.background_area > 0; }
  // Learns from one frame: `object` its pixels, the rest of `domain` background (255 = set).
  void learn(const Image<std::uint32_t>& rgba, const cv::Mat1b& object, const cv::Mat1b& domain);
  // H(Phi) (255 = the object) after L inside `domain`, Phi starting at `silhouette`.
  cv::Mat1b segment(const Image<std::uint32_t>& rgba, const cv::Mat1b& silhouette, const cv::Mat1b& domain);

  const ColourHistograms& histograms() const noexcept { return histograms_; }
  // Back to histograms learned before (ObjectLearner::roll_back).
  void restore(const ColourHistograms& histograms) { histograms_ = histograms; }

 private:
  ObjectAppearanceConfig config_;
  LevelSetKernels kernels_;
  LevelSet level_set_;
  engine::Stream stream_;
  ColourHistograms histograms_;
};

}  // namespace slamm::objects
