#include "robot/planning/robot_collision_model.h"

#include <algorithm>
#include <variant>

#include "robot/planning/distance.h"

namespace slamm::planning {
namespace {

using robot::RobotModel;

Convex to_convex(const robot::CollisionShape& shape) {
  if (const auto* c = std::get_if<robot::Capsule>(&shape))
    return make_capsule(c->from, c->to, c->radius);
  if (const auto* b = std::get_if<robot::Box>(&shape)) return make_box(b->pose, b->size);
  const auto& s = std::get<robot::Sphere>(shape);
  return make_sphere(s.centre, s.radius);
}

// Parent link of every link (none for the root).
std::vector<std::optional<std::size_t>> parent_links(const RobotModel& model) {
  std::vector<std::optional<std::size_t>> parent(model.link_count());
  for (std::size_t j = 0; j < model.description().joints.size(); ++j)
    parent[model.child_link(j)] = model.parent_link(j);
  return parent;
}

}  // namespace

RobotCollisionModel::RobotCollisionModel(const RobotModel& model) : model_(model) {
  const auto& d = model.description();
  const auto parent = parent_links(model);
  std::vector<int> geometry_of(model.link_count(), -1);
  for (std::size_t l = 0; l < d.links.size(); ++l) {
    if (d.links[l].collision.empty()) continue;
    LinkGeometry g;
    g.link = l;
    g.name = d.links[l].name;
    for (const auto& s : d.links[l].collision) g.shapes.push_back(to_convex(s));
    // The nearest arm joint link at or above this link decides what moves it.
    for (std::optional<std::size_t> up = l; up && !g.arm; up = parent[*up]) {
      for (robot::Side s : robot::kSides) {
        const auto& names = model.arm(s).link_names;
        const auto it = std::find(names.begin(), names.end(), d.links[*up].name);
        if (it != names.end()) {
          g.arm = s;
          g.anchor = static_cast<int>(it - names.begin());
        }
      }
    }
    for (robot::Side s : robot::kSides) {
      const auto& grip = d.gripper(s);
      for (std::size_t j = 0; j < d.joints.size(); ++j) {
        const auto& jn = d.joints[j].name;
        if ((jn == grip.finger_joint || jn == grip.mimic_joint) && model.child_link(j) == l)
          g.finger = true;
      }
    }
    geometry_of[l] = static_cast<int>(links_.size());
    links_.push_back(std::move(g));
  }
  // Adjacency with shapeless links collapsed: each geometry's nearest ancestor with shapes.
  const std::size_t n = links_.size();
  std::vector<int> shaped_parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    for (auto up = parent[links_[i].link]; up; up = parent[*up]) {
      if (geometry_of[*up] >= 0) {
        shaped_parent[i] = geometry_of[*up];
        break;
      }
    }
  }
  checked_.assign(n * n, true);
  const auto skip = [&](std::size_t a, std::size_t b) {
    checked_[a * n + b] = checked_[b * n + a] = false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    skip(i, i);
    if (shaped_parent[i] >= 0) skip(i, static_cast<std::size_t>(shaped_parent[i]));
  }
  robot::RobotState neutral;
  neutral.left = neutral.right = robot::baxter_neutral_configuration();
  const auto shapes = posed(neutral);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!pair_checked(a, b)) continue;
      bool overlap = false;
      for (const Convex& ca : shapes[a])
        for (const Convex& cb : shapes[b]) overlap = overlap || distance(ca, cb) <= 0;
      if (overlap) {
        skip(a, b);
        touching_at_neutral_.emplace_back(links_[a].name, links_[b].name);
      }
    }
  }
}

std::vector<std::vector<Convex>> RobotCollisionModel::posed(const robot::RobotState& state) const {
  const auto poses = robot::link_poses(model_, state);
  std::vector<std::vector<Convex>> out;
  out.reserve(links_.size());
  for (const LinkGeometry& g : links_) {
    std::vector<Convex> shapes;
    for (const Convex& c : g.shapes) shapes.push_back(transformed(poses[g.link], c));
    out.push_back(std::move(shapes));
  }
  return out;
}

double finger_position_for_width(const robot::RobotModel& model, robot::Side side, double width) {
  const auto& grip = model.description().gripper(side);
  const auto j = model.joint_index(grip.finger_joint);
  const auto& limits = model.description().joints[*j].limits;
  // The two fingers move symmetrically (mimic -1): each takes half of the opening.
  return std::clamp((width - grip.closed_width) / 2, limits.lower, limits.upper);
}

}  // namespace slamm::planning
