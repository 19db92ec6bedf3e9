#include "robot/sim/json_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "robot/sim/scene_error.h"

namespace slamm::sim {
namespace {

std::string type_name(const nlohmann::json& v) { return v.type_name(); }

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

void JsonNode::fail(const std::string& problem) const {
  throw SceneError(*source_, path_, problem);
}

double JsonNode::number() const {
  if (!value_->is_number()) fail("must be a number, not " + type_name(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("must be finite");
  return x;
}

double JsonNode::positive() const {
  const double x = number();
  if (!(x > 0)) fail(fmt::format("must be positive (is {})", x));
  return x;
}

double JsonNode::non_negative() const {
  const double x = number();
  if (x < 0) fail(fmt::format("must not be negative (is {})", x));
  return x;
}

double JsonNode::in_range(double lo, double hi) const {
  const double x = number();
  if (x < lo || x > hi) fail(fmt::format("must lie in [{}, {}] (is {})", lo, hi, x));
  return x;
}

int JsonNode::positive_int() const {
  if (!value_->is_number_integer()) fail("must be an integer, not " + type_name(*value_));
  const auto x = value_->get<std::int64_t>();
  if (x <= 0 || x > std::numeric_limits<int>::max())
    fail(fmt::format("must be positive (is {})", x));
  return static_cast<int>(x);
}

std::uint64_t JsonNode::unsigned_int() const {
  if (!value_->is_number_integer()) fail("must be an integer, not " + type_name(*value_));
  if (!value_->is_number_unsigned()) fail("must not be negative");
  return value_->get<std::uint64_t>();
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false, not " + type_name(*value_));
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("must be a string, not " + type_name(*value_));
  return value_->get<std::string>();
}

std::vector<JsonNode> JsonNode::array(std::size_t size) const {
  if (!value_->is_array()) fail("must be an array, not " + type_name(*value_));
  if (size != 0 && value_->size() != size) {
    fail(fmt::format("must have {} elements (has {})", size, value_->size()));
  }
  std::vector<JsonNode> items;
  items.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    items.emplace_back((*value_)[i], fmt::format("{}[{}]", path_, i), *source_);
  }
  return items;
}

Eigen::Vector2d JsonNode::vec2() const {
  const auto a = array(2);
  return {a[0].number(), a[1].number()};
}

Eigen::Vector3d JsonNode::vec3() const {
  const auto a = array(3);
  return {a[0].number(), a[1].number(), a[2].number()};
}

JsonNode JsonNode::child(const nlohmann::json& value, const std::string& key) const {
  return JsonNode(value, child_path(path_, key), *source_);
}

JsonObject::JsonObject(const JsonNode& node, std::initializer_list<const char*> allowed_keys)
    : node_(node) {
  if (!node.raw().is_object()) node.fail("must be an object, not " + type_name(node.raw()));
  for (const auto& item : node.raw().items()) {
    bool known = false;
    std::string expected;
    for (const char* key : allowed_keys) {
      known = known || item.key() == key;
      expected += (expected.empty() ? "" : ", ") + std::string(key);
    }
    if (!known)
      node.child(item.value(), item.key()).fail("unknown key (expected " + expected + ")");
  }
}

JsonNode JsonObject::required(const char* key) const {
  const auto it = node_.raw().find(key);
  if (it == node_.raw().end()) node_.child(node_.raw(), key).fail("missing");
  return node_.child(*it, key);
}

std::optional<JsonNode> JsonObject::optional(const char* key) const {
  const auto it = node_.raw().find(key);
  if (it == node_.raw().end()) return std::nullopt;
  return node_.child(*it, key);
}

bool JsonObject::has(const char* key) const { return node_.raw().contains(key); }

std::size_t JsonObject::one_of(std::initializer_list<const char*> keys) const {
  std::string names;
  for (const char* key : keys) names += (names.empty() ? "" : ", ") + std::string(key);
  std::size_t found = keys.size();
  std::size_t i = 0;
  for (const char* key : keys) {
    if (has(key)) {
      if (found != keys.size()) node_.fail("give exactly one of " + names + ", not several");
      found = i;
    }
    ++i;
  }
  if (found == keys.size()) node_.fail("missing one of " + names);
  return found;
}

}  // namespace slamm::sim
