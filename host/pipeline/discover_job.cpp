#include "host/pipeline/discover_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <vector>

#include "host/core/input_error.h"
#include "host/discovery/candidates.h"
#include "host/discovery/overlay.h"
#include "host/discovery/pixel_pr.h"
#include "host/discovery/pr_plot.h"
#include "host/discovery/segment_video.h"
#include "host/discovery/spectral_superpixels.h"
#include "host/discovery/supervoxel_metrics.h"
#include "host/io/atomic_file.h"
#include "host/io/image_io.h"
#include "host/pipeline/discovery_report.h"

namespace slamm {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The methods to run, checked before any frame is read: a bad name fails at once. `all` runs
// every method.
std::vector<const discovery::SegmentationMethod*> chosen_methods(const std::string& name) {
  if (name != "all") return {&discovery::find_method(name)};
  std::vector<const discovery::SegmentationMethod*> chosen;
  for (const auto& m : discovery::segmentation_methods()) chosen.push_back(&m);
  return chosen;
}

// `count` frame indices spread evenly over [0, frames), first and last included; every frame
// when count < 0.
std::vector<std::size_t> overlay_frames(std::size_t frames, int count) {
  std::vector<std::size_t> picks;
  const auto n = count < 0 ? frames : std::min(frames, static_cast<std::size_t>(count));
  for (std::size_t j = 0; j < n; ++j) picks.push_back(n == 1 ? 0 : j * (frames - 1) / (n - 1));
  return picks;
}

}  // namespace

void run_discover(const DiscoverOptions& o) {
  const auto methods = chosen_methods(o.method);
  const auto dataset = io::open_dataset(o.dataset, o.format, o.depth_scale);
  const DiscoveryInput in = load_discovery_input(*dataset, o.frames);
  const auto plane = discovery::fit_support_plane(in.video);
  if (!plane) throw InputError(o.dataset, "no dominant support plane in the depth of the chosen frames");
  std::error_code ec;
  std::filesystem::create_directories(o.out / "segments", ec);
  if (ec) throw InputError(o.out, "cannot create the output folder");

  nlohmann::json candidates_out{{"dataset", o.dataset.string()},
                                {"frames", in.frame_ids},
                                {"poses", in.ground_truth_poses ? "ground_truth" : "identity"},
                                {"support_plane", plane_json(*plane)},
                                {"methods", nlohmann::json::object()}};
  nlohmann::json metrics_out{{"frames", in.frame_ids},
                             {"width", in.video.K.width},
                             {"height", in.video.K.height},
                             {"ground_truth", in.truth.has_value()},
                             {"methods", nlohmann::json::object()}};
  // The pr.json: per method the per-frame precision and recall, their means, and the
  // seconds spent (the spectral method's split into its stages).
  nlohmann::json pr_out{{"frames", in.frame_ids}, {"methods", nlohmann::json::object()}};
  std::vector<discovery::PrCurve> curves;  // OUT/pr.png
  for (const discovery::SegmentationMethod* m : methods) {
    auto start = Clock::now();
    nlohmann::json seconds = nlohmann::json::object();
    discovery::LabelVideo labels;
    if (m->name == "spectral") {
      discovery::SpectralTimings st;
      labels = discovery::spectral_segments(in.video, {}, {}, &st);
      discovery::check_labels(in.video, labels);
      seconds = {{"flow", st.flow},       {"affinities", st.affinities}, {"eigen", st.eigen},
                 {"kmeans", st.kmeans},   {"labelling", st.labelling},   {"merge", st.merge}};
    } else {
      labels = discovery::segment_video(m->name, in.video);
    }
    const double segment_ms = ms_since(start);
    seconds["segment"] = segment_ms / 1000;
    start = Clock::now();
    const auto candidates = discovery::extract_candidates(in.video, labels, *plane);
    const double candidates_ms = ms_since(start);

    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : candidates) list.push_back(candidate_json(c, in.frame_ids));
    candidates_out["methods"][m->name] = {{"title", m->title}, {"candidates", std::move(list)}};
    nlohmann::json metrics{{"title", m->title},
                           {"candidates", candidates.size()},
                           {"ms", {{"segment", segment_ms}, {"candidates", candidates_ms}}}};
    std::string summary = fmt::format("{}: {} candidates in {} frames, {:.0f} ms", m->name, candidates.size(),
                                      in.video.frames.size(), segment_ms + candidates_ms);
    if (in.truth) {
      const auto called = discovery::candidate_label_video(labels, candidates);
      const discovery::VideoPr pr = discovery::video_pr(called, *in.truth);
      metrics["pr"] = pr_json(pr);
      metrics["items"] = items_json(discovery::item_coverage(called, *in.truth));
      // Only the candidates' segments: what the method calls object.
      metrics["candidate_purity"] = purity_json(discovery::segment_purity(called, *in.truth), candidates);
      curves.push_back({m->name, discovery::method_colour(m->name), {}, {}});
      for (const discovery::FramePr& f : pr.frames) {
        curves.back().precision.push_back(f.precision);
        curves.back().recall.push_back(f.recall);
      }
      metrics["undersegmentation_error"] = discovery::undersegmentation_error(labels, *in.truth);
      const discovery::BoundaryRecall br = discovery::boundary_recall(labels, *in.truth);
      metrics["boundary_recall"] = br.spatiotemporal;
      metrics["boundary_recall_2d"] = br.spatial;
      summary += fmt::format("; precision {:.3f} recall {:.3f} F1 {:.3f}", pr.precision_mean, pr.recall_mean,
                             pr.f1_mean);
      seconds["candidates"] = candidates_ms / 1000;
      seconds["total"] = (segment_ms + candidates_ms) / 1000;
      nlohmann::json p = pr_json(pr);
      pr_out["methods"][m->name] = {{"title", m->title},
                                    {"precision", p["precision"]},
                                    {"recall", p["recall"]},
                                    {"f1", p["f1"]},
                                    {"precision_mean", pr.precision_mean},
                                    {"recall_mean", pr.recall_mean},
                                    {"f1_mean", pr.f1_mean},
                                    {"candidates", candidates.size()},
                                    {"seconds", seconds}};
    }
    metrics_out["methods"][m->name] = std::move(metrics);
    for (const std::size_t t : overlay_frames(in.video.frames.size(), o.overlays))
      io::write_image_atomic(o.out / "segments" / fmt::format("{}_{}.png", m->name, in.frame_ids[t]),
                             discovery::draw_overlay(in.video.frames[t].bgr, labels[t], candidates, t));
    fmt::print("{}\n", summary);
  }
  io::write_text_atomic(o.out / "candidates.json", candidates_out.dump(1) + "\n");
  io::write_text_atomic(o.out / "metrics.json", metrics_out.dump(2) + "\n");
  if (in.truth) {
    io::write_text_atomic(o.out / "pr.json", pr_out.dump(2) + "\n");
    io::write_image_atomic(o.out / "pr.png",
                           discovery::draw_pr_plot(curves, in.frame_ids,
                                                   "Pixel precision and recall of object pixels per frame"));
  }
  fmt::print("wrote {}\n", o.out.string());
}

}  // namespace slamm
