// Strict reading of a JSON document that remembers where each value came from, so that every
// complaint names its key path ("objects[3].pose.position"). Unknown keys, missing keys and
// wrong types are all errors: a typo in a scene file must never silently become a default.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace slamm::sim {

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const std::string& path() const { return path_; }
  const nlohmann::json& raw() const { return *value_; }
  // The node for `value` found under `key` of this one.
  JsonNode child(const nlohmann::json& value, const std::string& key) const;

  // Throws SceneError "<source>: <path>: <problem>".
  [[noreturn]] void fail(const std::string& problem) const;

  double number() const;        // any finite number
  double positive() const;      // > 0
  double non_negative() const;  // >= 0
  double in_range(double lo, double hi) const;
  int positive_int() const;
  std::uint64_t unsigned_int() const;
  bool boolean() const;
  std::string string() const;
  // The elements of an array of exactly `size` elements (or any size when size is 0).
  std::vector<JsonNode> array(std::size_t size = 0) const;
  Eigen::Vector2d vec2() const;
  Eigen::Vector3d vec3() const;

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* source_;
};

// A JSON object whose allowed keys are declared up front: any other key fails at construction,
// before a "missing key" could hide the typo that caused it.
class JsonObject {
 public:
  JsonObject(const JsonNode& node, std::initializer_list<const char*> allowed_keys);

  JsonNode required(const char* key) const;
  std::optional<JsonNode> optional(const char* key) const;
  bool has(const char* key) const;
  // Exactly one of the keys must be present; returns its index in `keys`.
  std::size_t one_of(std::initializer_list<const char*> keys) const;
  const JsonNode& node() const { return node_; }

 private:
  JsonNode node_;
};

}  // namespace slamm::sim
