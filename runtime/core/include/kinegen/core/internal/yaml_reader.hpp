// Reading YAML files with positions: every complaint names the file, the
// node's line and column, and the key path ("joints[2].alpha"), and throws
// Error (a FileError such as RobotFileError or CameraFileError). The robot-file
// and camera-file parsers both read through it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/file_error.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen {

template <class Error>
class YamlReader {
 public:
  explicit YamlReader(std::string path) : path_(std::move(path)) {}

  // The document in `text`; an empty file and malformed YAML are errors.
  YAML::Node load(const std::string& text) const {
    expect_utf8<Error>(text, path_);
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw Error(path_, e.mark.line + 1, e.mark.column + 1, "", "malformed YAML: " + e.msg);
    }
    if (!root || root.IsNull()) throw Error(path_, 1, 1, "", "the file is empty");
    return root;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& reason) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null() || mark.line < 0) throw Error(path_, 0, 0, key, reason);
    throw Error(path_, mark.line + 1, mark.column + 1, key, reason);
  }

  // A mapping whose keys are all in `allowed` (scalar keys only, each once).
  void expect_map(const YAML::Node& node, const std::string& key, const std::set<std::string>& allowed) const {
    expect_unique_keys(node, key);
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      if (!allowed.count(name)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, join(key, name), "unknown key (allowed: " + list + ")");
      }
    }
  }

  // A mapping with plain, distinct keys (yaml-cpp would keep one of two equal
  // keys silently).
  void expect_unique_keys(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(node, key, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) fail(entry.first, key, "a key must be a plain word, not a list or mapping");
      if (!seen.insert(entry.first.Scalar()).second) {
        fail(entry.first, join(key, entry.first.Scalar()), "duplicated key (each key may appear once)");
      }
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& name) const {
    const YAML::Node child = map[name];
    if (!child) fail(map, join(key, name), "missing required key");
    return child;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a number");
    double value = 0;
    if (!YAML::convert<double>::decode(node, value)) fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    if (!std::isfinite(value)) fail(node, key, "must be finite, got '" + node.Scalar() + "'");
    return value;
  }

  // A number whose magnitude is at most `max` (in `unit`, named in the message).
  double bounded(const YAML::Node& node, const std::string& key, double max, const std::string& unit) const {
    const double value = number(node, key);
    const std::string problem = limits::range_problem(value, max, unit);
    if (!problem.empty()) fail(node, key, problem + ", got " + node.Scalar());
    return value;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t count) const {
    if (!node.IsSequence() || node.size() != count) {
      fail(node, key, "expected a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) values.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return values;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key, 3);
    return {v[0], v[1], v[2]};
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.Scalar();
  }

  // One of a fixed set of words, e.g. units.length: mm | m.
  template <class E>
  E choice(const YAML::Node& node, const std::string& key, std::initializer_list<std::pair<const char*, E>> options) const {
    const std::string word = text(node, key);
    std::string list;
    for (const auto& [name, value] : options) {
      if (word == name) return value;
      list += (list.empty() ? "'" : " or '") + std::string(name) + "'";
    }
    fail(node, key, "must be " + list + ", got '" + word + "'");
  }

  static std::string join(const std::string& parent, const std::string& child) {
    return parent.empty() ? child : parent + "." + child;
  }
  static int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace kinegen
