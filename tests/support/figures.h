// Figures for people: with SLAMM_TEST_FIGURES=<folder> set, tests write the images they check
// (ray casts, masks, normal maps) there, so a person can look at what a test saw.
#pragma once

#include <opencv2/core/mat.hpp>

#include <string>

namespace slamm::test {

// Writes `image` as <SLAMM_TEST_FIGURES>/<name> when the variable is set; otherwise nothing.
void write_figure(const std::string& name, const cv::Mat& image);

}  // namespace slamm::test
