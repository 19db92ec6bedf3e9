#include "host/sim/robot_appearance.h"

namespace slamm {
namespace {

sim::Appearance plain(float r, float g, float b) {
  sim::Appearance a;
  a.color = sim::Rgb(r, g, b);
  return a;
}

}  // namespace

sim::Appearance robot_link_appearance(std::string_view name) {
  const auto has = [&](std::string_view part) { return name.find(part) != std::string_view::npos; };
  if (has("finger")) return plain(0.55f, 0.55f, 0.57f);
  if (has("gripper") || has("hand")) return plain(0.12f, 0.12f, 0.13f);
  // The long segments of each arm are Baxter's red shells; the short ones its dark joints.
  if (has("upper_shoulder") || has("upper_elbow") || has("upper_forearm"))
    return plain(0.70f, 0.09f, 0.11f);
  if (has("head")) return plain(0.08f, 0.08f, 0.08f);
  return plain(0.20f, 0.20f, 0.21f);
}

}  // namespace slamm
