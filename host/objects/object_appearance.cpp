#include "host/objects/object_appearance.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "host/objects/mask_image.h"
#include "host/objects/signed_distance.h"
#include "host/objects/tracking_domain.h"

namespace slamm::objects {

ObjectAppearance::ObjectAppearance(engine::Context& context, int width, int height, const ObjectAppearanceConfig& config)
    : config_(config), kernels_(context), level_set_(context, kernels_, width, height), stream_(context) {}

void ObjectAppearance::learn(const Image<std::uint32_t>& rgba, const cv::Mat1b& object, const cv::Mat1b& domain) {
  const ColourHistograms observed = build_histograms(rgba, from_mat(object), from_mat(domain));
  update_histograms(histograms_, observed, config_.learning_rate);
}

cv::Mat1b ObjectAppearance::segment(const Image<std::uint32_t>& rgba, const cv::Mat1b& silhouette,
                                    const cv::Mat1b& domain) {
  level_set_.set_phi(signed_distance(from_mat(silhouette)));
  level_set_.set_domain({from_mat(domain), cv::boundingRect(domain)});
  level_set_.set_posteriors(posteriors(histograms_, rgba));
  stream_.begin();
  level_set_.record_iterations(stream_, config_.iterations, config_.level_set);
  level_set_.record_mask(stream_);
  stream_.submit_and_wait();
  cv::Mat1b h = to_mat(level_set_.read_mask());
  cv::bitwise_and(h, domain, h);
  return h;
}

}  // namespace slamm::objects
