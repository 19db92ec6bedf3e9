#include "host/discovery/pr_plot.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace slamm::discovery {
namespace {

constexpr int kWidth = 900, kPanelHeight = 330, kTitleHeight = 44, kLeft = 86, kRight = 30, kTop = 24,
              kBottom = 58;
const cv::Scalar kInk(30, 30, 30), kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void centred_text(cv::Mat3b& img, const std::string& text, cv::Point centre, double scale, int thickness) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, thickness, &base);
  cv::putText(img, text, centre + cv::Point(-s.width / 2, s.height / 2), kFont, scale, kInk, thickness, cv::LINE_AA);
}

// Text turned 90 degrees counter-clockwise, centred on `centre` (the y-axis label).
void vertical_text(cv::Mat3b& img, const std::string& text, cv::Point centre, double scale) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::Mat3b strip(s.height + base + 4, s.width + 4, cv::Vec3b(255, 255, 255));
  cv::putText(strip, text, cv::Point(2, s.height + 2), kFont, scale, kInk, 1, cv::LINE_AA);
  cv::Mat3b turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect at(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  const cv::Rect inside = at & cv::Rect(0, 0, img.cols, img.rows);
  turned(cv::Rect(inside.tl() - at.tl(), inside.size())).copyTo(img(inside));
}

// One panel: values of every curve against the frame index, y from 0 to 1.
void draw_panel(cv::Mat3b& img, int top, const std::vector<PrCurve>& curves, const std::vector<std::string>& x_labels,
                bool recall) {
  const cv::Rect plot(kLeft, top + kTop, kWidth - kLeft - kRight, kPanelHeight - kTop - kBottom);
  const auto n = x_labels.size();
  auto px = [&](std::size_t i) {
    return plot.x + (n == 1 ? plot.width / 2
                            : static_cast<int>(std::lround(static_cast<double>(i) * plot.width / static_cast<double>(n - 1))));
  };
  auto py = [&](double v) {
    return plot.y + plot.height - static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * plot.height));
  };
  // Grid and y ticks every 0.1, labelled every 0.2.
  for (int j = 0; j <= 10; ++j) {
    const int y = py(j / 10.0);
    cv::line(img, {plot.x, y}, {plot.br().x, y}, kGrid, 1);
    cv::line(img, {plot.x - (j % 2 == 0 ? 6 : 3), y}, {plot.x, y}, kInk, 1);
    if (j % 2 == 0) {
      const std::string label = fixed(j / 10.0, 1);
      int base = 0;
      const cv::Size s = cv::getTextSize(label, kFont, 0.45, 1, &base);
      cv::putText(img, label, {plot.x - 10 - s.width, y + s.height / 2}, kFont, 0.45, kInk, 1, cv::LINE_AA);
    }
  }
  // x ticks: every frame when they fit, else every k-th (first and last always).
  const std::size_t every = std::max<std::size_t>(1, (n + 11) / 12);
  for (std::size_t i = 0; i < n; ++i) {
    const int x = px(i);
    cv::line(img, {x, plot.br().y}, {x, plot.br().y + 5}, kInk, 1);
    if (i % every == 0 || i + 1 == n) centred_text(img, x_labels[i], {x, plot.br().y + 16}, 0.4, 1);
  }
  cv::rectangle(img, plot, kInk, 1);
  centred_text(img, "frame", {plot.x + plot.width / 2, plot.br().y + 40}, 0.5, 1);
  vertical_text(img, recall ? "recall" : "precision", {22, plot.y + plot.height / 2}, 0.55);
  // Curves with a marker per frame, the first (the proposed method) drawn last, on top.
  for (auto it = curves.rbegin(); it != curves.rend(); ++it) {
    const PrCurve& c = *it;
    const std::vector<double>& v = recall ? c.recall : c.precision;
    for (std::size_t i = 0; i + 1 < n; ++i)
      cv::line(img, {px(i), py(v[i])}, {px(i + 1), py(v[i + 1])}, c.colour, 2, cv::LINE_AA);
    for (std::size_t i = 0; i < n; ++i) cv::circle(img, {px(i), py(v[i])}, 4, c.colour, cv::FILLED, cv::LINE_AA);
  }
  // Legend in the lower left (curves near 1 are the interesting ones), with the means.
  int width = 0;
  std::vector<std::string> entries;
  for (const PrCurve& c : curves) {
    const std::vector<double>& v = recall ? c.recall : c.precision;
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(n);
    entries.push_back(c.name + " (mean " + fixed(mean, 3) + ")");
    int base = 0;
    width = std::max(width, cv::getTextSize(entries.back(), kFont, 0.45, 1, &base).width);
  }
  const int row = 20;
  const cv::Rect box(plot.x + 10, plot.br().y - 10 - row * static_cast<int>(curves.size()) - 8, width + 50,
                     row * static_cast<int>(curves.size()) + 8);
  cv::rectangle(img, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, box, kInk, 1);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const int y = box.y + 4 + row * static_cast<int>(i) + row / 2;
    cv::line(img, {box.x + 8, y}, {box.x + 32, y}, curves[i].colour, 2, cv::LINE_AA);
    cv::circle(img, {box.x + 20, y}, 4, curves[i].colour, cv::FILLED, cv::LINE_AA);
    cv::putText(img, entries[i], {box.x + 40, y + 5}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Scalar method_colour(const std::string& method) {
  if (method == "spectral" || method == "ssc") return {40, 40, 220};
  if (method == "fh" || method == "egbis") return {60, 170, 40};
  if (method == "gbh") return {200, 90, 30};
  return {120, 120, 120};
}

cv::Mat3b draw_pr_plot(const std::vector<PrCurve>& curves, const std::vector<std::string>& x_labels,
                       const std::string& title) {
  if (curves.empty() || x_labels.empty()) throw std::invalid_argument("pr plot: no curves or no frames");
  for (const PrCurve& c : curves)
    if (c.precision.size() != x_labels.size() || c.recall.size() != x_labels.size())
      throw std::invalid_argument("pr plot: curve " + c.name + " has another number of frames");
  cv::Mat3b img(kTitleHeight + 2 * kPanelHeight, kWidth, cv::Vec3b(255, 255, 255));
  centred_text(img, title, {kWidth / 2, kTitleHeight / 2 + 4}, 0.6, 1);
  draw_panel(img, kTitleHeight, curves, x_labels, false);
  draw_panel(img, kTitleHeight + kPanelHeight, curves, x_labels, true);
  return img;
}

}  // namespace slamm::discovery
