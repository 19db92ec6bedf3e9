#include "host/pipeline/run_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/context.h"
#include "host/core/input_error.h"
#include "host/core/interrupt.h"
#include "host/core/progress_line.h"
#include "host/core/stats.h"
#include "host/pipeline/summary_json.h"
#include "host/discovery/candidates.h"
#include "host/discovery/overlay.h"
#include "host/discovery/spectral_superpixels.h"
#include "host/discovery/support_plane.h"
#include "host/io/atomic_file.h"
#include "host/io/gltf_writer.h"
#include "host/io/image_io.h"
#include "host/io/ply_writer.h"
#include "host/io/preview_images.h"
#include "host/io/trajectory_io.h"
#include "host/mesh/marching_cubes.h"
#include "host/pipeline/candidate_box.h"
#include "host/pipeline/discovery_input.h"
#include "host/pipeline/discovery_report.h"
#include "host/pipeline/grasp_follower.h"
#include "host/pipeline/model_box.h"
#include "host/pipeline/motion_watch.h"
#include "host/pipeline/object_report.h"
#include "host/pipeline/object_stage_timings.h"
#include "host/objects/object_learner.h"
#include "host/pipeline/run_discovery.h"
#include "host/pipeline/run_figures.h"
#include "host/pipeline/run_session.h"
#include "host/pipeline/sim_job.h"
#include "host/sim/render_world.h"
#include "host/slam/raycaster.h"
#include "host/slam/scene_slam.h"
#include "host/slam/volume_fit.h"
#include "host/verify/candidate_verdicts.h"
#include "robot/sim/scene_parser.h"
#if SLAMM_WITH_ROS
#include "host/pipeline/ros_session.h"
#endif

namespace slamm {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The table is within 2 m of the head camera; the floor and the room behind it are not S_0's business.
constexpr double kSceneDepth = 2.0;

// The simulator in-process, or (--ros) the robot and camera on the ROS graph.
std::unique_ptr<RunSession> open_session(engine::Context& context, const sim::Scene& scene, const RunOptions& o) {
  if (!o.ros) return std::make_unique<SimSession>(context, scene, SimScript{}, o.explore_frames);
#if SLAMM_WITH_ROS
  RosSessionOptions r;
  r.topics = o.topics;
  r.explore_frames = o.explore_frames;
  r.watchdog_s = o.watchdog_s;
  return std::make_unique<RosSession>(scene, r);
#else
  throw InputError("--ros", "this slamm was built without ROS (-DSLAMM_WITH_ROS=OFF)");
#endif
}

struct Exploration {
  discovery::DiscoveryVideo video;
  std::vector<Image<std::uint32_t>> masks;  // ground truth of the video's frames, for evaluation
  std::vector<Image<std::uint16_t>> raw_depth;  // the video's frames as the sensor gave them (object models' seeds)
  std::vector<Image<std::uint32_t>> raw_rgba;
  std::vector<io::StampedPose> trajectory;
  std::vector<double> frame_ms;
  int tracking_failures = 0;
  Pose slam_from_head = Pose::Identity();  // SLAM's last pose times the head kinematics' inverse
  // How far SLAM's camera is from the head's kinematics, per frame (both start at frame 0's):
  // in simulation the kinematics are exact, so this is SLAM's drift.
  std::vector<double> head_gap_m, head_gap_deg;
};

}  // namespace

void run_loop(const RunOptions& o) {
  if (o.explore_frames < 2) throw InputError("--explore-frames", "must be at least 2");
  if (o.discovery_frames < 2 || o.discovery_frames > o.explore_frames) {
    throw InputError("--discovery-frames", fmt::format("must be between 2 and --explore-frames ({})", o.explore_frames));
  }
  const sim::Scene scene = o.scene ? sim::load_scene(*o.scene) : sim::default_scene();
  std::error_code ec;
  std::filesystem::create_directories(o.out / "figures", ec);
  if (!ec) std::filesystem::create_directories(o.out / "objects", ec);
  if (ec) throw InputError(o.out, "cannot create the output folder");

  engine::Context context;
  const std::unique_ptr<RunSession> session_ptr = open_session(context, scene, o);
  RunSession& session = *session_ptr;
  const Intrinsics k = session.intrinsics();
  // Without a simulator in-process there is no ground truth to evaluate against.
  const bool truth = !o.ros;
  std::optional<SceneSlam> slam;
  Exploration ex;
  ex.video.K = k;
  const int stride = o.explore_frames / o.discovery_frames;

  // The progress display: the state, the current object, the frame.
  ProgressLine progress;
  // Explore: E and F on every frame.
  progress.note(fmt::format("explore: {} frames", o.explore_frames));
  session.report_status(nlohmann::json{{"state", "explore"}, {"frames", o.explore_frames}}.dump());
  const auto explore_start = Clock::now();
  for (int i = 0; i < o.explore_frames; ++i) {
    stop_if_interrupted(fmt::format("while exploring (frame {})", i));
    session.step([&](const SimRecord& r) {
      const SimFrame& f = *r.frame;
      if (!slam) {
        SceneSlamConfig config;
        config.volume = fit_volume(f.depth_mm, k, f.T_world_camera, config.preprocess,
                                   {.resolution = o.resolution, .max_depth = kSceneDepth});
        slam.emplace(context, k, config, f.T_world_camera);
      }
      // E starts where the head's motion since the last frame takes SLAM's last pose.
      FrameHints hints;
      if (i > 0) hints.guess = ex.slam_from_head * f.T_world_camera;
      const FrameReport report = slam->process_frame(f.depth_mm, f.rgba, hints);
      if (i > 0 && !report.tracked) ++ex.tracking_failures;
      ex.trajectory.push_back({r.time, report.world_from_camera});
      ex.frame_ms.push_back(report.frame_ms);
      ex.slam_from_head = report.world_from_camera * f.T_world_camera.inverse();
      const Pose gap = f.T_world_camera.inverse() * report.world_from_camera;
      ex.head_gap_m.push_back(gap.translation().norm());
      ex.head_gap_deg.push_back(rotation_degrees(gap));
      progress.update(fmt::format("[explore] frame {}/{}  {:.0f} ms  {}", i + 1, o.explore_frames, report.frame_ms,
                                  tracking_label(report, i == 0)));
      if (i % stride == 0 && static_cast<int>(ex.video.frames.size()) < o.discovery_frames) {
        ex.video.frames.push_back(discovery_frame(f, report.world_from_camera));
        if (truth) ex.masks.push_back(f.mask);
        ex.raw_depth.push_back(f.depth_mm);
        ex.raw_rgba.push_back(f.rgba);
      }
    });
  }
  const double explore_s = ms_since(explore_start) / 1000;
  progress.note(fmt::format("explore: done in {:.1f} s, {} tracking failures", explore_s, ex.tracking_failures));
  progress.update("[discover] spectral segments of the exploration frames", true);
  session.report_status(nlohmann::json{{"state", "discover"}}.dump());

  // Discover: D on the K frames.
  const RunDiscovery found = discover_candidates(ex.video);
  const discovery::SupportPlane& plane = found.plane;
  const discovery::LabelVideo& labels = found.labels;
  const std::vector<discovery::Candidate>& candidates = found.candidates;
  const std::vector<OrientedBox>& boxes = found.boxes;
  const double discover_s = found.seconds;
  progress.note(fmt::format("discover: {} candidates ({} segments) in {:.1f} s", candidates.size(), found.segments, discover_s));
  std::vector<std::string> frame_ids;
  for (std::size_t t = 0; t < ex.video.frames.size(); ++t) frame_ids.push_back(fmt::format("{:06d}", t * static_cast<std::size_t>(stride)));
  for (const std::size_t t : {std::size_t{0}, ex.video.frames.size() - 1}) {
    io::write_image_atomic(o.out / "figures" / fmt::format("discovery_{}.png", frame_ids[t]),
                           discovery::draw_overlay(ex.video.frames[t].bgr, labels[t], candidates, t));
  }

  std::vector<planning::ObjectEstimate> estimates;
  for (const auto& c : candidates) {
    estimates.push_back(candidate_estimate(c, plane, fmt::format("candidate_{:02d}", c.id)));
  }
  std::vector<objects::LearnerFrame> seeds;
  for (std::size_t t = 0; t < ex.video.frames.size(); ++t) {
    seeds.push_back({&ex.raw_depth[t], &ex.raw_rgba[t], ex.video.frames[t].T_wc});
  }
  CandidateVerdicts verdicts(boxes, k);
  MotionWatch watch(context, scene, session.robot_model(), k);

  // Manipulate and watch, one candidate at a time. Motion evidence for a candidate is what is
  // new in its footprint since its manipulation began: what earlier pokes moved into it
  // (S_0 is not updated while things move) is in the window's first frame already.
  std::vector<std::string> outcome(candidates.size());
  std::vector<double> watch_ms, gamma_ms, learn_ms;
  ObjectStageTimings learn_stages;  // per learned frame
  std::vector<int> healed_px;  // Gamma's motion pixels that each heal of S_0 took in
  nlohmann::json learned = nlohmann::json::array();
  std::vector<std::optional<RunFigure>> strongest(candidates.size());
  int frame = o.explore_frames;
  // Face the table (head pan 0), then keep the head still: every window sees one view.
  session.look(0.0);
  for (int idle = 0; idle < 2;) {
    stop_if_interrupted("while turning the head to the table");
    session.step([&](const SimRecord& r) { ex.trajectory.push_back({r.time, ex.slam_from_head * r.frame->T_world_camera}); });
    ++frame;
    idle = session.idle() ? idle + 1 : 0;
  }
  // S_0's Phong-shaded ray cast at the pose of the last frame watched: before the first poke and
  // after the last, it shows what the pokes moved and that S_0 healed.
  const auto write_scene_figure = [&](const std::string& name) {
    io::write_image_atomic(o.out / "figures" / name, io::intensity_preview(read_back(context, slam->virtual_view()).gray));
  };
  // Watches one manipulation of candidate i until the scene settles: S_0's view, Gamma, the
  // candidate's motion evidence (when `verify`) and its learner on every frame. After a poke
  // (`verify`) one more frame, at rest, heals S_0 where it changed: the next watch then starts
  // from the scene as it is, and scene.glb shows the objects where they ended.
  struct Watched {
    std::vector<sim::Pose> truth_poses;  // the objects' true poses at the last frame (evaluation)
    cv::Mat3b last_live;                 // the live image once the robot was idle
    int frames = 0;
    std::optional<Eigen::Vector3d> closing_in_object;  // a grasp's: GraspFollower::closing_in_object
  };
  const auto watch_manipulation = [&](std::size_t i, objects::ObjectLearner* learner, bool verify,
                                      int max_frames) {
    Watched w;
    FreshMotion fresh_motion;
    GraspFollower follower(session.robot_model());
    bool was_carried = false;  // the hand carried the object on the last frame
    int idle_frames = 0;
    double best_share = -1;
    while (idle_frames < o.settle_frames && w.frames < max_frames) {
      stop_if_interrupted(fmt::format("while watching {} (frame {})", estimates[i].name, frame));
      session.step([&](const SimRecord& r) {
        const auto t0 = Clock::now();
        const SimFrame& f = *r.frame;
        const Pose pose = ex.slam_from_head * f.T_world_camera;
        slam->view_frame(f.depth_mm, f.rgba, pose);
        const MotionSegmentation motion = watch.observe(*slam, *r.joints);
        if (watch_ms.empty()) write_scene_figure("scene_before_pokes.png");
        gamma_ms.push_back(watch.gpu_ms());
        if (r.object_poses) w.truth_poses = *r.object_poses;
        const cv::Mat1b fresh = fresh_motion(motion.mask);
        if (verify) verdicts.observe(frame, fresh, pose, i);
        // Once a grasp lost its object, what the camera sees of it falling is not its shape.
        if (learner && !session.dropped()) {
          const auto l0 = Clock::now();
          // Carried by a hand, the object is where the hand took it.
          const std::optional<Pose> carried =
              follower.predict(session.holding(), pose, *r.joints, learner->model().world_from_object());
          // Put back, it stands where the hand set it down (the arm's kinematics). Tracked by E
          // while the fingers opened and the arm left, the figure's model ended 6.5 mm from its
          // true pose and its box 1.6 cm off (standing: 1.8 mm, 3 mm).
          if (was_carried && !carried) learner->come_to_rest();
          was_carried = carried.has_value();
          learn_stages.add(
              learner->observe({&f.depth_mm, &f.rgba, pose}, watch.robot_mask(), fresh, carried ? &*carried : nullptr));
          follower.update(learner->model().world_from_object());
          learn_ms.push_back(ms_since(l0));
        }
        const double share = verdicts.evidence()[i].max_share;
        if (verify && share >= best_share) {  // ties: the later frame (a rejected candidate after its poke)
          best_share = share;
          strongest[i] = RunFigure{io::bgr_from_rgba(f.rgba), fresh.clone(), motion, box_footprint(boxes[i], pose, k), frame};
        }
        if (session.idle()) w.last_live = io::bgr_from_rgba(f.rgba);
        ex.trajectory.push_back({r.time, pose});
        watch_ms.push_back(ms_since(t0));
        progress.update(fmt::format("[{} {}/{}: {}] frame {}  watch {:.0f} ms (Gamma {:.1f} ms on the GPU), {}, "
                                    "motion regions {}{}",
                                    verify ? "poke" : "grasp", i + 1, candidates.size(), estimates[i].name, frame,
                                    watch_ms.back(), gamma_ms.back(), session.frame_source_note(),
                                    motion.regions.size(), learner ? fmt::format(", learning {:.0f} ms", learn_ms.back()) : ""));
      });
      ++frame;
      ++w.frames;
      idle_frames = session.idle() ? idle_frames + 1 : 0;
    }
    w.closing_in_object = follower.closing_in_object();
    if (verify) {
      stop_if_interrupted(fmt::format("while healing the scene model after {}", estimates[i].name));
      session.step([&](const SimRecord& r) {
        const SimFrame& f = *r.frame;
        const Pose pose = ex.slam_from_head * f.T_world_camera;
        slam->view_frame(f.depth_mm, f.rgba, pose);
        const MotionSegmentation motion = watch.observe(*slam, *r.joints);
        slam->heal_frame(f.depth_mm, f.rgba, pose, healing_mask(motion.mask, watch.robot_mask()));
        healed_px.push_back(cv::countNonZero(motion.mask));
        ex.trajectory.push_back({r.time, pose});
      });
      ++frame;
    }
    return w;
  };
  const auto others_than = [&](std::size_t i) {
    std::vector<planning::ObjectEstimate> others;
    for (std::size_t j = 0; j < estimates.size(); ++j) {
      if (j != i) others.push_back(estimates[j]);
    }
    return others;
  };

  // With --grasp the verified objects' learners stay: the grasp at the end goes on learning one
  // of them. (Without, each learner goes once its object is exported: ~50 MB of buffers each.)
  struct LearnedObject {
    std::size_t candidate;
    std::unique_ptr<objects::ObjectLearner> learner;
    std::size_t report;  // its entry in `learned`
  };
  std::vector<LearnedObject> kept;
  // The robot or the camera went away (SessionLost): the run stops there and reports what it has.
  std::optional<std::string> lost;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    // The candidate's 3D model learns from the poke's frames too: if it moves it is an object,
    // and what it showed while moving is what is known of it.
    std::unique_ptr<objects::ObjectLearner> learner;
    std::string learn_failure;
    try {
      learner = std::make_unique<objects::ObjectLearner>(context, k, boxes[i], plane);
      learner->seed(seeds, labels, candidates[i].label);
    } catch (const std::invalid_argument& e) {
      learner.reset();
      learn_failure = e.what();
    }
    session.report_status(nlohmann::json{{"state", "manipulate"}, {"candidate", estimates[i].name},
                                         {"index", i + 1}, {"of", candidates.size()}}.dump());
    Watched w;
    try {
      session.manipulate(estimates[i], others_than(i), RunSession::Manipulation::poke, {});
      w = watch_manipulation(i, learner.get(), true, o.max_manipulation_frames);
    } catch (const SessionLost& e) {
      lost = e.what();
      outcome[i] = "stopped: " + *lost;
      progress.note(fmt::format("manipulate {}: {}", estimates[i].name, outcome[i]));
      break;
    }
    if (session.last_plan_failure()) {
      outcome[i] = "unreachable: " + *session.last_plan_failure();
    } else if (w.frames >= o.max_manipulation_frames) {
      outcome[i] = "poke did not end";
    } else {
      outcome[i] = "poked";
    }
    const CandidateEvidence& e = verdicts.evidence()[i];
    progress.note(fmt::format("manipulate {}: {}; motion in {} of {} frames, max share {:.2f}", estimates[i].name,
                              outcome[i], e.frames_moving, e.frames_seen, e.max_share));
    if (outcome[i] == "poked" && e.verified(verdicts.params())) {
      learned.push_back(learn_report(o.out, static_cast<int>(learned.size()), candidates[i],
                                     truth_of(candidates[i], labels, ex.masks, scene), learner.get(), learn_failure,
                                     w.last_live, scene, w.truth_poses, ex.slam_from_head.inverse(), "poke"));
      if (learned.back()["learned"].get<bool>()) {
        const int id = learned.back()["id"].get<int>();
        session.report_object(id, ex.slam_from_head.inverse() * learner->model().world_from_object());
        session.report_status(nlohmann::json{{"state", "learned"}, {"object", id}, {"file", learned.back()["file"]}}.dump());
      }
      if (learner && o.grasp) kept.push_back({i, std::move(learner), learned.size() - 1});
    }
  }

  if (!watch_ms.empty()) write_scene_figure("scene_after_pokes.png");

  // Grasp (paper section III-B): the first verified object, narrowest first, that the gripper
  // can take is lifted and turned in front of the head camera, and its model goes on learning
  // from every side. With `regrasp` it is put back where it was taken and grasped again with
  // the fingers across the first grasp's, which hid where they held it. Last, because the arm
  // then holds it up in front of the camera.
  std::sort(kept.begin(), kept.end(), [&](const LearnedObject& a, const LearnedObject& b) {
    return boxes[a.candidate].extents.head<2>().minCoeff() < boxes[b.candidate].extents.head<2>().minCoeff();
  });
  if (lost) kept.clear();
  // One grasp of the kept object l and its watch. `box_in_object`: the box to plan on, in the
  // object's frame (nullopt: the model's own, below); set to the one planned on.
  enum class Held { held, unplanned, failed, dropped };
  int frames_undone = 0;  // by the last grasp that dropped its object
  const auto grasp = [&](LearnedObject& l, const planning::GraspRequest& request, const char* which, Watched& w,
                         std::optional<planning::ObjectEstimate>& box_in_object) {
    const std::size_t i = l.candidate;
    const Pose world_from_object = l.learner->model().world_from_object();
    // Planned on what the model learned, where it was last tracked: its poke moved the object,
    // and the model saw more of it than discovery, whose box centres on the visible face (the
    // default scene's figure: 1.4 cm short, 4.2 cm wide for 4.9). The last tracked pose even
    // when the last frames lost it (the figure: too few pixels once the arm passes in front); a
    // grasp that then finds nothing is handled (dropped()). A model that never tracked knows no
    // more than discovery: then discovery's estimate.
    planning::ObjectEstimate now = estimates[i];
    std::string on = "discovery's box (its model never tracked it)";
    if (box_in_object) {
      now = *box_in_object;
      now.T_world_object = world_from_object * box_in_object->T_world_object;
      on = "the first grasp's box, where the object was put back";
    } else if (l.learner->frames_tracked() > 0) {
      if (const Mesh mesh = l.learner->model().mesh(); !mesh.empty()) {
        const ModelBox box = model_box(l.learner->model(), mesh);
        now = model_estimate(box, estimates[i].name);
        on = box.round ? "its model's box (round)" : "its model's box";
      }
    }
    box_in_object = now;
    box_in_object->T_world_object = world_from_object.inverse() * now.T_world_object;
    progress.note(fmt::format("{} {}: planned on {}: centre ({:.3f}, {:.3f}, {:.3f}), extents {:.3f} x {:.3f} x {:.3f} m",
                              which, estimates[i].name, on, now.T_world_object.translation().x(),
                              now.T_world_object.translation().y(), now.T_world_object.translation().z(), now.extents.x(),
                              now.extents.y(), now.extents.z()));
    l.learner->come_to_rest();  // the last motion is over: the object stands until the fingers move it
    l.learner->checkpoint();    // what it knows before these fingers touch it (a drop undoes the grasp)
    session.manipulate(now, others_than(i), RunSession::Manipulation::grasp, request);
    w = watch_manipulation(i, l.learner.get(), false, o.max_grasp_frames);
    if (session.last_plan_failure()) {
      progress.note(fmt::format("{} {}: {}", which, estimates[i].name, *session.last_plan_failure()));
      return Held::unplanned;
    }
    // A dropped object is handled, not fatal: the arm stopped and let go, the model goes back
    // to what it was before this grasp (the frames of the slip were fused where the hand held
    // the object: ObjectLearner::checkpoint), and no other grasp follows (where the object
    // fell, among what the other grasps were planned around, is not known).
    if (session.dropped()) {
      frames_undone = l.learner->roll_back();
      progress.note(fmt::format("{} {}: dropped: {}; its model is as it was before this grasp ({} fused frames undone)",
                                which, estimates[i].name, *session.dropped(), frames_undone));
      return Held::dropped;
    }
    if (session.last_execution_failure()) {
      progress.note(fmt::format("{} {}: {}", which, estimates[i].name, *session.last_execution_failure()));
      return Held::failed;
    }
    progress.note(fmt::format("{} {}: turned in front of the camera for {} frames{}", which, estimates[i].name, w.frames,
                              request.put_back ? " and put back" : ""));
    return Held::held;
  };
  const auto outcome_json = [&](Held h, const Watched& w) {
    nlohmann::json j = {{"result", h == Held::held        ? "held"
                                   : h == Held::unplanned ? "unplanned"
                                   : h == Held::failed    ? "failed"
                                                          : "dropped"},
                        {"frames", w.frames}};
    if (h == Held::unplanned) j["detail"] = *session.last_plan_failure();
    if (h == Held::failed) j["detail"] = *session.last_execution_failure();
    if (h == Held::dropped) {
      j["detail"] = *session.dropped();
      j["frames_undone"] = frames_undone;
    }
    return j;
  };
  for (LearnedObject& l : kept) {
    const std::size_t i = l.candidate;
    Watched w;
    std::optional<planning::ObjectEstimate> box;
    const Held first = grasp(l, {.put_back = o.regrasp}, "grasp", w, box);
    if (first == Held::unplanned) continue;
    if (first == Held::dropped) {  // the model the poke taught stays as it was written
      learned[l.report]["grasp"] = outcome_json(first, w);
      break;
    }
    nlohmann::json result = outcome_json(first, w);
    // What each phase left of the model, against the truth (none without a simulator): the
    // poke's as its report had it, then the model after each grasp, with the frames fused.
    nlohmann::json phases = nlohmann::json::array();
    const auto phase = [&](const char* after, nlohmann::json measures) {
      if (!measures.contains("surface_error_mm")) return;
      measures["after"] = after;
      phases.push_back(std::move(measures));
    };
    const auto measured_now = [&](const char* after) {
      const Mesh mesh = l.learner->model().mesh();
      if (mesh.empty()) return;
      nlohmann::json measures = truth_measures(mesh, l.learner->model().world_from_object(), learned[l.report]["name_gt"],
                                               scene, w.truth_poses, ex.slam_from_head.inverse());
      measures["frames_fused"] = l.learner->model().frames_fused();
      phase(after, std::move(measures));
    };
    nlohmann::json poked = nlohmann::json::object();
    for (const char* key :
         {"surface_error_mm", "surface_error_p90_mm", "surface_coverage", "tracked_surface_error_mm", "frames_fused"}) {
      if (learned[l.report].contains(key)) poked[key] = learned[l.report][key];
    }
    phase("poke", poked);
    measured_now("grasp");
    if (first == Held::held && o.regrasp && w.closing_in_object) {
      // Across the first grasp's fingers, where the model now has the object. On the box the
      // first grasp took it by: it stands where the hand put it back, and the model's own box
      // has grown from the carried views (the default scene's figure 48 -> 51 mm wide, which
      // left the open fingers 1 mm less room each side).
      const Eigen::Vector3d closing = l.learner->model().world_from_object().linear() * *w.closing_in_object;
      Watched again;
      const Held second = grasp(l, {.closing_across = closing}, "regrasp", again, box);
      result["regrasp"] = outcome_json(second, again);
      // Rolled back, the learner's last mask is the first grasp's last frame's again: its
      // tracking figure goes over that frame, not over the table after the object fell. The
      // truth is what it is now: the model no longer knows where the object lies.
      if (second == Held::dropped) again.last_live = w.last_live;
      w = std::move(again);
      measured_now("regrasp");
    }
    const nlohmann::json before = learned[l.report];
    learned[l.report] = learn_report(o.out, before["id"].get<int>(), candidates[i], before["name_gt"], l.learner.get(),
                                     "", w.last_live, scene, w.truth_poses, ex.slam_from_head.inverse(), "grasp");
    learned[l.report]["grasp"] = result;
    if (!phases.empty()) learned[l.report]["phases"] = phases;
    break;
  }

  // Verify and export.
  nlohmann::json list = nlohmann::json::array();
  int verified = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CandidateEvidence& e = verdicts.evidence()[i];
    if (outcome[i].empty()) outcome[i] = "not manipulated: the run stopped";
    const bool reached = outcome[i] == "poked";
    const std::string verdict = !reached ? "unverified" : e.verified(verdicts.params()) ? "verified" : "rejected";
    verified += verdict == "verified";
    list.push_back({{"id", candidates[i].id},
                    {"name", estimates[i].name},
                    {"manipulation", outcome[i]},
                    {"verdict", verdict},
                    {"frames_seen", e.frames_seen},
                    {"frames_moving", e.frames_moving},
                    {"first_moving_frame", e.first_moving_frame},
                    {"max_share", e.max_share},
                    {"truth", truth_of(candidates[i], labels, ex.masks, scene)}});
    if (strongest[i]) {
      io::write_image_atomic(o.out / "figures" / fmt::format("verify_{}.png", estimates[i].name),
                             draw_run_figure(*strongest[i], verdict));
    }
  }
  io::write_text_atomic(o.out / "verification.json",
                        nlohmann::json{{"candidates", list},
                                       {"truth_note", "simulator ground truth, for evaluation; the run does not read it"}}
                                .dump(1) + "\n");
  nlohmann::json cand{{"frames", frame_ids}, {"support_plane", plane_json(plane)}, {"candidates", nlohmann::json::array()}};
  for (const auto& c : candidates) cand["candidates"].push_back(candidate_json(c, frame_ids));
  io::write_text_atomic(o.out / "candidates.json", cand.dump(1) + "\n");
  nlohmann::json rejected = nlohmann::json::array();
  for (const auto& c : list) {
    if (c["verdict"] != "verified") {
      rejected.push_back({{"candidate", c["id"]}, {"name", c["name"]}, {"truth", c["truth"]},
                          {"reason", c["verdict"] == "rejected" ? "no motion in its footprint after its poke"
                                                                : c["manipulation"].get<std::string>()}});
    }
  }
  io::write_text_atomic(o.out / "report.json",
                        nlohmann::json{{"objects", learned},
                                       {"rejected", rejected},
                                       {"timings_ms", {{"watch_frame", summary_json(watch_ms)},
                                                       {"gamma_gpu", summary_json(gamma_ms)},
                                                       {"learn_frame", summary_json(learn_ms)}}},
                                       {"per_object_frame_ms", summary_json(learn_ms)},
                                       {"per_object_stage_ms", learn_stages.json()},
                                       {"stopped", lost ? nlohmann::json(*lost) : nlohmann::json(nullptr)},
                                       {"truth_note", "name_gt and surface_error_mm come from the simulator, for evaluation"}}
                            .dump(1) + "\n");
  io::write_tum_trajectory(o.out / "trajectory.txt", ex.trajectory);
  const Mesh mesh = marching_cubes(slam->volume().download(context));
  io::write_glb(o.out / "scene.glb", mesh, "scene", 0);
  io::write_ply(o.out / "scene.ply", mesh);
  nlohmann::json metrics{{"explore_frames", o.explore_frames},
                         {"tracking_failures", ex.tracking_failures},
                         {"candidates", candidates.size()},
                         {"verified", verified},
                         {"healed_pixels", healed_px},
                         {"explore_slam_vs_head", {{"m", summary_json(ex.head_gap_m)}, {"deg", summary_json(ex.head_gap_deg)}}},
                         {"seconds", {{"explore", explore_s}, {"discover", discover_s}}},
                         {"ms", {{"explore_frame", summary_json(ex.frame_ms)},
                                 {"watch_frame", summary_json(watch_ms)},
                                 {"gamma_gpu", summary_json(gamma_ms)}}}};
  io::write_text_atomic(o.out / "metrics.json", metrics.dump(2) + "\n");
  progress.note(fmt::format("verify: {} of {} candidates verified; wrote {}", verified, candidates.size(), o.out.string()));
  session.report_status(nlohmann::json{{"state", lost ? "stopped" : "done"}, {"verified", verified}}.dump());
  if (lost) {
    throw SessionLost(fmt::format("the run stopped: {} (what it learned until then is in {})", *lost, o.out.string()));
  }
}

}  // namespace slamm
