// The scene description: the embedded default scene (the paper's Fig. 8 test scene) parses and
// is physically sensible for Baxter and its camera; every kind of bad scene file is one
// SceneError line that names the file and the key to fix.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene_error.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"
#include "tests/support/temp_dir.h"

namespace slamm::sim {
namespace {

using nlohmann::json;

// Expects `text` (a scene named "bad.json") to fail with one line naming the file, the key path
// and the problem.
void expect_scene_error(const std::string& text, const std::string& key_path,
                        const std::string& problem) {
  try {
    parse_scene(text, "bad.json");
    ADD_FAILURE() << "expected a SceneError at " << key_path;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.json: ", 0), 0u) << what;
    EXPECT_NE(what.find(key_path + ": "), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

json default_json() { return json::parse(default_scene_json()); }

void expect_error(const json& doc, const std::string& key_path, const std::string& problem) {
  expect_scene_error(doc.dump(2), key_path, problem);
}

double extent_along(const SceneObject& o, const Eigen::Vector3d& u) {
  double hi = -1e9;
  for (const Part& p : o.parts) {
    hi = std::max(hi, support_point(p.shape, o.T_world_object * p.T_object_part, u).dot(u));
  }
  return hi;
}

TEST(SceneDescription, DefaultSceneHoldsThePapersObjects) {
  const Scene s = default_scene();
  EXPECT_EQ(s.source, "tabletop.json");
  std::vector<std::string> names;
  for (const SceneObject& o : s.objects) names.push_back(o.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gray_box", "tape_dispenser", "yellow_button",
                                             "green_android", "blue_box", "yellow_figure"}));
  ASSERT_EQ(s.decals.size(), 1u);
  EXPECT_EQ(s.decals[0].name, "white_paper");
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  EXPECT_EQ(s.camera.fps, 20);
  EXPECT_TRUE(s.camera.noise.quantization.enabled && s.camera.noise.axial.enabled &&
              s.camera.noise.grazing.enabled && s.camera.noise.edges.enabled);
  // The android is a compound: body cylinder, head sphere, two arm capsules.
  EXPECT_EQ(s.objects[3].parts.size(), 4u);
  EXPECT_EQ(s.objects[3].parts[1].shape.kind, ShapeKind::kSphere);
}

TEST(SceneDescription, EveryObjectRestsOnTheTableTop) {
  const Scene s = default_scene();
  for (const SceneObject& o : s.objects) {
    EXPECT_NEAR(lowest_z(o, o.T_world_object), s.table.height, 1e-12) << o.name;
  }
}

TEST(SceneDescription, TheGraspTargetFitsBetweenTheFingers) {
  const Scene s = default_scene();
  const SceneObject& fig = s.objects[5];
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& u : axes) {
    const double width = extent_along(fig, u) + extent_along(fig, -u);
    EXPECT_LE(width, 0.06) << "along " << u.transpose();
  }
}

// Baxter's s1 joints (shoulders) from baxter.md: arm mount (0.024645, +-0.219645, 0.118588),
// yaw +-45 deg, then s0 (0.055695, 0, 0.011038) and s1 (0.069, 0, 0.27035) in the mount frame.
TEST(SceneDescription, EveryObjectIsWithinAnArmsReachAndInFront) {
  const Scene s = default_scene();
  for (const SceneObject& o : s.objects) {
    const Eigen::Vector3d p = s.T_world_torso.inverse() * o.T_world_object.translation();
    double nearest = 1e9;
    for (int side : {1, -1}) {
      const Eigen::AngleAxisd yaw(side * std::numbers::pi / 4, Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d s1 = Eigen::Vector3d(0.024645, side * 0.219645, 0.118588) +
                                 yaw * Eigen::Vector3d(0.055695 + 0.069, 0, 0.011038 + 0.27035);
      nearest = std::min(nearest, (p - s1).norm());
    }
    EXPECT_LT(nearest, 0.95) << o.name;  // reach to the fingertips is about 1.0-1.07 m
    EXPECT_GT(p.x(), 0.5) << o.name;
  }
}

// The camera is the robot's RGB-D sensor (its description's head.rgbd_optical), placed as the
// scene places the robot; the URDF's own head camera, 10 deg below the horizon, would see
// none of the table.
TEST(SceneDescription, TheHeadCameraSeesEveryObjectAndDecal) {
  const Scene s = default_scene();
  const robot::RobotModel baxter = robot::baxter_model();
  const Pose T_camera_world = camera_pose_in_world(s, baxter.head()).inverse();
  const Camera& c = s.camera;
  auto expect_in_view = [&](const Eigen::Vector3d& p_world, const std::string& what) {
    const Eigen::Vector3d p = T_camera_world * p_world;
    ASSERT_GT(p.z(), c.min_depth) << what;
    const double u = c.fx * p.x() / p.z() + c.cx;
    const double v = c.fy * p.y() / p.z() + c.cy;
    EXPECT_TRUE(u > 20 && u < c.width - 20 && v > 20 && v < c.height - 20)
        << what << " projects to " << u << ", " << v;
  };
  for (const SceneObject& o : s.objects) expect_in_view(o.T_world_object.translation(), o.name);
  for (const Decal& d : s.decals) expect_in_view(d.T_world_decal.translation(), d.name);
  // Image "up" (-y) points up in the world.
  EXPECT_LT(camera_pose_in_world(s, baxter.head()).linear().col(1).z(), 0);
}

TEST(SceneDescription, TheEmbeddedSceneIsTheAssetFile) {
  const Scene from_file = load_scene(SLAMM_SOURCE_DIR "/assets/scenes/tabletop.json");
  const Scene embedded = default_scene();
  ASSERT_EQ(from_file.objects.size(), embedded.objects.size());
  for (std::size_t i = 0; i < embedded.objects.size(); ++i) {
    EXPECT_TRUE(from_file.objects[i].T_world_object.isApprox(embedded.objects[i].T_world_object));
  }
}

TEST(SceneDescription, TheSecondSceneLoadsWithItsObjectsOnTheBench) {
  // assets/scenes/workbench.json (the e2e test's second scene): six objects, one decal, all
  // resting on the table top.
  const Scene s = load_scene(SLAMM_SOURCE_DIR "/assets/scenes/workbench.json");
  EXPECT_NE(s.source.find("workbench.json"), std::string::npos);
  ASSERT_EQ(s.objects.size(), 6u);
  ASSERT_EQ(s.decals.size(), 1u);
  for (const SceneObject& o : s.objects) EXPECT_GT(o.T_world_object.translation().z(), 0.74) << o.name;
}

TEST(SceneDescription, UnknownKeyIsNamed) {
  json doc = default_json();
  doc["objects"][3]["colour"] = "#ffffff";
  expect_error(doc, "objects[3].colour", "unknown key");
  doc = default_json();
  doc["camera"]["noise"]["axial"]["sigma"] = 0.1;
  expect_error(doc, "camera.noise.axial.sigma", "unknown key");
}

TEST(SceneDescription, MissingFieldIsNamed) {
  json doc = default_json();
  doc["objects"][2].erase("mass");
  expect_error(doc, "objects[2].mass", "missing");
  doc = default_json();
  doc.erase("seed");
  expect_error(doc, "seed", "missing");
  doc = default_json();
  doc["objects"][0].erase("color");
  expect_error(doc, "objects[0]", "missing one of color, texture");
}

TEST(SceneDescription, WrongTypeIsNamed) {
  json doc = default_json();
  doc["objects"][1]["mass"] = "heavy";
  expect_error(doc, "objects[1].mass", "must be a number");
  doc = default_json();
  doc["camera"]["noise"]["edges"]["enabled"] = 1;
  expect_error(doc, "camera.noise.edges.enabled", "true or false");
}

TEST(SceneDescription, NegativeOrZeroSizeIsNamed) {
  json doc = default_json();
  doc["objects"][3]["parts"][0]["size"][1] = -0.07;
  expect_error(doc, "objects[3].parts[0].size[1]", "must be positive");
  doc = default_json();
  doc["objects"][0]["size"][2] = 0;
  expect_error(doc, "objects[0].size[2]", "must be positive");
  doc = default_json();
  doc["table"]["height"] = -0.78;
  expect_error(doc, "table.height", "must be positive");
  doc = default_json();
  doc["objects"][4]["mass"] = 0;
  expect_error(doc, "objects[4].mass", "must be positive");
}

TEST(SceneDescription, InterpenetratingObjectsAreNamed) {
  json doc = default_json();
  // The blue box (objects[4]) moved onto the yellow button (objects[2]).
  doc["objects"][4]["pose"]["position"] = {0.86, 0.09};
  expect_error(doc, "objects[4].pose", "interpenetrates objects[2] ('yellow_button')");
  // Touching but not overlapping is fine: a 0.12 x 0.09 box beside its twin, 0.5 mm apart.
  doc = default_json();
  doc["objects"] = json::array();
  json box = default_json()["objects"][0];
  box["pose"] = {{"position", {0.9, 0.0}}, {"yaw_deg", 0}};
  doc["objects"].push_back(box);
  box["name"] = "twin";
  box["pose"]["position"] = {0.9 + 0.1205, 0.0};
  doc["objects"].push_back(box);
  EXPECT_NO_THROW(parse_scene(doc.dump(), "touching.json"));
  box["pose"]["position"] = {0.9 + 0.119, 0.0};
  doc["objects"][1] = box;
  expect_error(doc, "objects[1].pose", "interpenetrates objects[0]");
}

TEST(SceneDescription, ObjectOffTheTableIsNamed) {
  json doc = default_json();
  doc["objects"][0]["pose"]["position"] = {1.5, 0.3};
  expect_error(doc, "objects[0].pose.position", "off the table");
  doc = default_json();
  // Overhanging the left (+y) edge at y = 0.6 by a few centimetres.
  doc["objects"][5]["pose"]["position"] = {0.9, 0.59};
  expect_error(doc, "objects[5].pose.position", "past its +y edge");
  doc = default_json();
  doc["decals"][0]["pose"]["position"] = {0.45, 0.0};
  expect_error(doc, "decals[0].pose.position", "past its -x edge");
}

TEST(SceneDescription, BadJsonIsOneLineWithItsPosition) {
  std::string text(default_scene_json());
  text.resize(text.size() / 2);
  expect_scene_error(text, "", "not valid JSON");
  expect_scene_error("{\"seed\": 1,,}", "", "line 1");
  expect_scene_error("[1, 2]", "", "must be an object");
}

TEST(SceneDescription, OtherMistakesAreNamed) {
  json doc = default_json();
  doc["objects"][1]["name"] = "gray_box";
  expect_error(doc, "objects[1].name", "already used by objects[0]");
  doc = default_json();
  doc["objects"][0]["texture"] = {
      {"type", "checker"}, {"colors", {"#000000", "#ffffff"}}, {"scale", 0.01}};
  expect_error(doc, "objects[0]", "exactly one of color, texture");
  doc = default_json();
  doc["objects"][0]["pose"]["quaternion"] = {1, 0, 0, 0};
  expect_error(doc, "objects[0].pose", "exactly one of yaw_deg, quaternion");
  doc = default_json();
  doc["objects"][1]["parts"][1]["pose"]["quaternion"] = {0.5, 0.5, 0, 0};
  expect_error(doc, "objects[1].parts[1].pose.quaternion", "unit quaternion");
  doc = default_json();
  doc["objects"][0]["shape"] = "cone";
  expect_error(doc, "objects[0].shape", "not a shape");
  doc = default_json();
  doc["objects"][0]["color"] = "#ggg000";
  expect_error(doc, "objects[0].color", "not a colour");
  doc = default_json();
  doc["objects"][0]["color"] = {0.5, 1.5, 0.5};
  expect_error(doc, "objects[0].color[1]", "must lie in [0, 1]");
  doc = default_json();
  doc["objects"][2]["size"] = {0.04, 0.035, 0.01};
  expect_error(doc, "objects[2].size", "must have 2 elements");
  doc = default_json();
  doc["robot"]["torso_pose"]["position"] = {0.9, 0.0, 0.93};
  expect_error(doc, "robot.torso_pose.position", "stand in the table");
  doc = default_json();
  // One source for where the camera is: the robot description. A scene saying otherwise is
  // told so, not silently ignored (it used to hold a mount that the robot model contradicted).
  doc["camera"]["mount"] = {{"position", {0.188, 0.0, 0.75}}, {"look_at", {0.72, 0.0, -0.12}}};
  expect_error(doc, "camera.mount", "head.rgbd_optical");
  doc = default_json();
  doc["lights"][1]["position"] = {0, 0, 1};
  expect_error(doc, "lights[1].position", "directional light has no position");
}

TEST(SceneDescription, LoadingAFileNamesItsPath) {
  test::TempDir dir;
  json doc = default_json();
  doc["objects"][3]["size"] = {0.1, 0.1, 0.1};  // a compound takes no size
  const auto path = dir.write("scene.json", doc.dump());
  try {
    load_scene(path);
    ADD_FAILURE() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": objects[3].size: ", 0), 0u)
        << e.what();
  }
  EXPECT_THROW(load_scene(dir.path() / "missing.json"), SceneError);
  const auto good = dir.write("good.json", default_scene_json());
  EXPECT_EQ(load_scene(good).objects.size(), 6u);
}

}  // namespace
}  // namespace slamm::sim
