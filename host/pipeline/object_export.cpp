#include "host/pipeline/object_export.h"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "host/io/gltf_writer.h"
#include "host/io/image_io.h"
#include "host/io/ply_writer.h"
#include "host/mesh/mesh_views.h"

namespace slamm {

Mesh transformed(const Mesh& mesh, const Pose& pose) {
  Mesh out = mesh;
  for (auto& p : out.positions) {
    const Eigen::Vector3d q = pose * Eigen::Vector3d(p.x, p.y, p.z);
    p = glm::vec3(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
  }
  return out;
}

ObjectFiles export_object(const std::filesystem::path& out, int id, const std::string& name,
                          const objects::ObjectLearner& learner, const Mesh& mesh, const cv::Mat3b& live_bgr) {
  const std::string stem = fmt::format("object_{:02d}", id);
  ObjectFiles files{"objects/" + stem + ".glb", "objects/" + stem + ".ply"};
  const Pose& pose = learner.model().world_from_object();
  io::write_glb(out / files.glb, {io::GltfNode{name, id, pose, &mesh}});
  io::write_ply(out / files.ply, transformed(mesh, pose));

  // Tracking mask: the object's pixels of the last frame tinted green over the live image.
  cv::Mat3b overlay = live_bgr.clone();
  const cv::Mat1b& mask = learner.last_mask();
  if (!mask.empty()) {
    cv::Mat3b tint(overlay.size(), cv::Vec3b(40, 220, 40));
    cv::Mat3b blended;
    cv::addWeighted(overlay, 0.45, tint, 0.55, 0, blended);
    blended.copyTo(overlay, mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(overlay, contours, -1, cv::Scalar(40, 255, 40), 1);
  }
  io::write_image_atomic(out / "figures" / (stem + "_tracking.png"), overlay);
  const Image<float> gray = learner.model().predicted_gray();
  cv::Mat1f g(gray.height, gray.width, const_cast<float*>(gray.pixels.data()));
  cv::Mat1b g8;
  g.convertTo(g8, CV_8U, 255.0);
  io::write_image_atomic(out / "figures" / (stem + "_model.png"), g8);
  // The mesh from four sides: whether the model is closed (a grasped object turned before
  // the camera) or only seen from where the camera stood.
  io::write_image_atomic(out / "figures" / (stem + "_views.png"), mesh_views(mesh));
  return files;
}

}  // namespace slamm
