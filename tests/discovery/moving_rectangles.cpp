#include "tests/discovery/moving_rectangles.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace slamm::test {
namespace {

cv::Vec3f to_lab(const cv::Vec3b& bgr) {
  cv::Mat3f m(1, 1, cv::Vec3f(bgr[0] / 255.0f, bgr[1] / 255.0f, bgr[2] / 255.0f));
  cv::cvtColor(m, m, cv::COLOR_BGR2Lab);
  return m(0, 0);
}

}  // namespace

MovingRectangles moving_rectangles(std::mt19937& rng, int frames, int count, int width, int height) {
  std::uniform_real_distribution<double> u01(0, 1);
  auto uniform = [&](double a, double b) { return a + (b - a) * u01(rng); };
  auto uniform_int = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };

  // Background: a mid-tone colour with smooth random texture of +-18 per channel, moving as a
  // whole (a panning camera) by its own shift; drawn larger than the frame and cropped.
  const int margin = 4 * frames + 8;
  const cv::Vec3f base(static_cast<float>(uniform(90, 160)), static_cast<float>(uniform(90, 160)),
                       static_cast<float>(uniform(90, 160)));
  cv::Mat3f noise(height + 2 * margin, width + 2 * margin);
  cv::theRNG().state = rng();  // cv::randn draws from OpenCV's RNG: seed it from ours
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(1));
  cv::GaussianBlur(noise, noise, cv::Size(), 3.0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(noise, mean, stddev);
  cv::Mat3f texture;
  noise.convertTo(texture, CV_32FC3, 18.0 / std::max(1e-6, stddev[0]));
  texture += cv::Scalar(base[0], base[1], base[2]);
  const cv::Vec3f base_lab = to_lab(cv::Vec3b(static_cast<uchar>(base[0]), static_cast<uchar>(base[1]), static_cast<uchar>(base[2])));

  // Background plane z = z0 + gx * (x - cx) + gy * (y - cy) in metres (pixels x, y).
  const double z0 = uniform(1.4, 1.8), gx = uniform(-1e-3, 1e-3), gy = uniform(-1e-3, 1e-3);
  const cv::Point bg_shift(uniform_int(-3, 3), uniform_int(-3, 3));

  MovingRectangles out;
  const float fw = static_cast<float>(width), fh = static_cast<float>(height);
  out.video.K = {fw * 1.6f, fw * 1.6f, fw / 2 - 0.5f, fh / 2 - 0.5f, width, height};
  struct Rect {
    cv::Rect start;
    cv::Point shift;
    cv::Vec3b colour;
    double z;
  };
  std::vector<Rect> rects;
  std::vector<cv::Vec3f> labs{base_lab};
  for (int attempt = 0; static_cast<int>(rects.size()) < count; ++attempt) {
    if (attempt > 100000) throw std::runtime_error("moving_rectangles: no room for the rectangles");
    Rect r;
    const int lo = height * 5 / 24, hi = height * 3 / 8;  // 50-90 pixels at 320x240
    const int w = uniform_int(lo, hi), h = uniform_int(lo, hi);
    r.shift = cv::Point(uniform_int(-3, 3), uniform_int(-3, 3));
    const int span = frames - 1;
    // Keep the whole track inside the frame, 4 pixels from the border.
    const int x_lo = 4 + std::max(0, -r.shift.x * span), x_hi = width - 4 - w - std::max(0, r.shift.x * span);
    const int y_lo = 4 + std::max(0, -r.shift.y * span), y_hi = height - 4 - h - std::max(0, r.shift.y * span);
    if (x_hi < x_lo || y_hi < y_lo) continue;
    r.start = cv::Rect(uniform_int(x_lo, x_hi), uniform_int(y_lo, y_hi), w, h);
    bool clear = true;
    for (const Rect& o : rects)
      for (int t = 0; t < frames && clear; ++t) {
        const cv::Rect a = r.start + r.shift * t, b = o.start + o.shift * t;
        const cv::Rect grown(b.x - 12, b.y - 12, b.width + 24, b.height + 24);
        clear = (a & grown).area() == 0;
      }
    if (!clear) continue;
    r.colour = cv::Vec3b(static_cast<uchar>(uniform_int(0, 255)), static_cast<uchar>(uniform_int(0, 255)),
                         static_cast<uchar>(uniform_int(0, 255)));
    const cv::Vec3f lab = to_lab(r.colour);
    bool distinct = true;
    for (const cv::Vec3f& o : labs) distinct = distinct && cv::norm(lab - o) >= 45;
    if (!distinct) continue;
    r.z = uniform(0.8, 1.1);
    labs.push_back(lab);
    rects.push_back(r);
  }

  std::normal_distribution<float> pixel_noise(0, 2.0f);
  out.boxes.resize(rects.size());
  for (int t = 0; t < frames; ++t) {
    discovery::DiscoveryFrame f;
    f.bgr.create(height, width);
    f.depth.create(height, width);
    const cv::Point o(margin - bg_shift.x * t, margin - bg_shift.y * t);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const cv::Vec3f c = texture(y + o.y, x + o.x);
        for (int ch = 0; ch < 3; ++ch) f.bgr(y, x)[ch] = cv::saturate_cast<uchar>(c[ch]);
        f.depth(y, x) = static_cast<float>(z0 + gx * (x - width / 2) + gy * (y - height / 2));
      }
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const cv::Rect box = rects[i].start + rects[i].shift * t;
      out.boxes[i].push_back(box);
      for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x) {
          for (int ch = 0; ch < 3; ++ch) f.bgr(y, x)[ch] = cv::saturate_cast<uchar>(rects[i].colour[ch] + pixel_noise(rng));
          f.depth(y, x) = static_cast<float>(rects[i].z);
        }
    }
    out.video.frames.push_back(f);
  }
  return out;
}

std::vector<RectangleMatch> match_rectangles(const MovingRectangles& scene, const discovery::LabelVideo& labels,
                                             int max_pieces, double piece_precision) {
  std::vector<RectangleMatch> out;
  const std::size_t frames = labels.size();
  std::map<int, long> segment_size;
  for (const cv::Mat1i& l : labels)
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) ++segment_size[l(y, x)];
  for (const std::vector<cv::Rect>& track : scene.boxes) {
    std::map<int, long> overlap;
    long area = 0;
    for (std::size_t t = 0; t < frames; ++t) {
      const cv::Mat1i roi = labels[t](track[t]);
      area += track[t].area();
      for (int y = 0; y < roi.rows; ++y)
        for (int x = 0; x < roi.cols; ++x) ++overlap[roi(y, x)];
    }
    std::vector<std::pair<long, int>> by_overlap;  // (pixels inside, id), largest first
    for (const auto& [id, n] : overlap) by_overlap.emplace_back(n, id);
    std::sort(by_overlap.begin(), by_overlap.end(), std::greater<>());
    RectangleMatch m;
    long covered = 0;
    for (const auto& [n, id] : by_overlap) {
      if (static_cast<int>(m.pieces.size()) == max_pieces) break;
      const double precision = static_cast<double>(n) / static_cast<double>(segment_size[id]);
      if (!m.pieces.empty() && precision < piece_precision) continue;
      m.precision = m.pieces.empty() ? precision : std::min(m.precision, precision);
      m.pieces.push_back(id);
      covered += n;
    }
    m.segment = m.pieces.front();
    m.coverage = static_cast<double>(covered) / static_cast<double>(area);
    m.worst_frame_coverage = 1;
    for (std::size_t t = 0; t < frames; ++t) {
      const cv::Mat1i roi = labels[t](track[t]);
      int inside = 0;
      for (int piece : m.pieces) inside += cv::countNonZero(roi == piece);
      m.worst_frame_coverage = std::min(m.worst_frame_coverage, static_cast<double>(inside) / track[t].area());
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace slamm::test
