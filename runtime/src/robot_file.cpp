#include "kinegen/robot_file.hpp"
#include "kinegen/urdf_file.hpp"

#include "kinegen/error_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace kinegen {

RobotFileError::RobotFileError(std::string file, int line, int column, std::string key,
                               const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         (key.empty() ? "" : key + ": ") + reason),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

namespace {

// Walks the YAML tree; every failure names the file, the node's position and the key path.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& reason) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) throw RobotFileError(path_, 0, 0, key, reason);
    throw RobotFileError(path_, mark.line + 1, mark.column + 1, key, reason);
  }

  void expect_map(const YAML::Node& node, const std::string& key,
                  const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, key, "expected a mapping");
    for (const auto& entry : node) {
      const std::string name = entry.first.as<std::string>();
      if (!allowed.count(name)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, join(key, name), "unknown key (allowed: " + list + ")");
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
    if (!YAML::convert<double>::decode(node, value)) {
      fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(node, key, "must be finite, got '" + node.Scalar() + "'");
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.Scalar();
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, key, "expected a list of 3 numbers");
    return {number(node[0], key + "[0]"), number(node[1], key + "[1]"), number(node[2], key + "[2]")};
  }

  // One of a fixed set of words, e.g. units.length: mm | m.
  template <class E>
  E choice(const YAML::Node& node, const std::string& key,
           std::initializer_list<std::pair<const char*, E>> options) const {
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

 private:
  std::string path_;
};

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

}  // namespace

ChainModel parse_robot_text(const std::string& source, const std::string& path) {
  if (path.size() > 5 && path.compare(path.size() - 5, 5, ".urdf") == 0) return parse_urdf_text(source, path);
  Reader r(path);
  YAML::Node root;
  try {
    root = YAML::Load(source);
  } catch (const YAML::ParserException& e) {
    throw RobotFileError(path, e.mark.line + 1, e.mark.column + 1, "", "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw RobotFileError(path, 1, 1, "", "the file is empty");
  r.expect_map(root, "", {"name", "description", "units", "convention", "joints", "base", "tool", "errors"});

  ChainModel model;
  model.source_path = path;
  model.source_text = source;

  const YAML::Node name = r.required(root, "", "name");
  model.name = r.text(name, "name");
  static const std::regex identifier("[a-z][a-z0-9_]*");
  if (!std::regex_match(model.name, identifier)) {
    r.fail(name, "name", "must be a lower-case identifier ([a-z][a-z0-9_]*), got '" + model.name + "'");
  }
  if (root["description"]) model.description = r.text(root["description"], "description");

  const YAML::Node units = r.required(root, "", "units");
  r.expect_map(units, "units", {"length", "angle"});
  model.length_unit = r.choice<LengthUnit>(r.required(units, "units", "length"), "units.length",
                                           {{"mm", LengthUnit::Millimetre}, {"m", LengthUnit::Metre}});
  model.file_angle_unit = r.choice<AngleUnit>(r.required(units, "units", "angle"), "units.angle",
                                              {{"deg", AngleUnit::Degree}, {"rad", AngleUnit::Radian}});
  const double to_rad = model.file_angle_unit == AngleUnit::Degree ? M_PI / 180.0 : 1.0;
  model.convention = r.choice<DhConvention>(
      r.required(root, "", "convention"), "convention",
      {{"standard_dh", DhConvention::Standard}, {"modified_dh", DhConvention::Modified}});

  auto read_transform = [&](const char* key) {
    const YAML::Node node = root[key];
    if (!node) return Eigen::Isometry3d::Identity();
    r.expect_map(node, key, {"xyz", "rpy"});
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (node["xyz"]) xyz = r.vector3(node["xyz"], std::string(key) + ".xyz");
    if (node["rpy"]) rpy = r.vector3(node["rpy"], std::string(key) + ".rpy") * to_rad;
    return xyz_rpy(xyz, rpy);
  };
  model.base = read_transform("base");
  model.tool = read_transform("tool");

  const YAML::Node joints = r.required(root, "", "joints");
  if (!joints.IsSequence()) r.fail(joints, "joints", "expected a list of joints");
  if (joints.size() == 0) r.fail(joints, "joints", "a robot needs at least one joint");
  if (joints.size() > 32) r.fail(joints, "joints", "more than 32 joints is not supported");

  for (std::size_t i = 0; i < joints.size(); ++i) {
    const YAML::Node j = joints[i];
    const std::string key = "joints[" + std::to_string(i) + "]";
    r.expect_map(j, key, {"name", "type", "a", "d", "alpha", "theta", "limits"});
    Joint joint;
    joint.source_line = line_of(j);
    joint.name = j["name"] ? r.text(j["name"], key + ".name") : "joint" + std::to_string(i + 1);

    joint.type = r.choice<JointType>(r.required(j, key, "type"), key + ".type",
                                     {{"revolute", JointType::Revolute}, {"prismatic", JointType::Prismatic}});
    DhRow row;
    row.a = r.number(r.required(j, key, "a"), key + ".a");
    row.d = r.number(r.required(j, key, "d"), key + ".d");
    row.alpha = r.number(r.required(j, key, "alpha"), key + ".alpha") * to_rad;
    row.theta = r.number(r.required(j, key, "theta"), key + ".theta") * to_rad;

    const YAML::Node limits = r.required(j, key, "limits");
    if (!limits.IsSequence() || limits.size() != 2) {
      r.fail(limits, key + ".limits", "expected [min, max]");
    }
    const double unit = joint.type == JointType::Revolute ? to_rad : 1.0;
    joint.lower = r.number(limits[0], key + ".limits[0]") * unit;
    joint.upper = r.number(limits[1], key + ".limits[1]") * unit;
    if (joint.lower > joint.upper) {
      r.fail(limits, key + ".limits", "min is greater than max");
    }

    // Standard DH: A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Modified (Craig):
    // A = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), row i holding alpha_{i-1}, a_{i-1}.
    // The joint variable adds to theta (revolute) or to d (prismatic).
    const bool standard = model.convention == DhConvention::Standard;
    if (joint.type == JointType::Revolute) {
      joint.offset = row.theta;
      joint.before = standard ? Eigen::Isometry3d::Identity() : rot_x(row.alpha) * translation(row.a, 0, 0);
      joint.after = standard ? translation(0, 0, row.d) * translation(row.a, 0, 0) * rot_x(row.alpha)
                             : translation(0, 0, row.d);
    } else {
      joint.offset = row.d;
      joint.before = standard ? rot_z(row.theta) : rot_x(row.alpha) * translation(row.a, 0, 0) * rot_z(row.theta);
      joint.after = standard ? translation(row.a, 0, 0) * rot_x(row.alpha) : Eigen::Isometry3d::Identity();
    }
    model.dh.push_back(row);
    model.joints.push_back(joint);
  }

  // A calibrated robot: identified error parameters by name, translations in
  // the file's length unit, rotations in its angle unit; unnamed ones are 0.
  if (const YAML::Node errors = root["errors"]) {
    if (!errors.IsMap()) r.fail(errors, "errors", "expected a mapping of error parameters (eps_x0: value, ...)");
    const int count = kErrorsPerFrame * (model.dof() + 1);
    Eigen::VectorXd eps = Eigen::VectorXd::Zero(count);
    for (const auto& entry : errors) {
      const std::string name = entry.first.as<std::string>();
      int index = -1;
      for (int i = 0; i < count; ++i) {
        if (error_parameter_name(i) == name) index = i;
      }
      if (index < 0) {
        r.fail(entry.first, "errors." + name,
               "unknown error parameter (this robot has eps_x0 ... " + error_parameter_name(count - 1) + ")");
      }
      const bool rotation = index % kErrorsPerFrame >= kErrP;
      eps[index] = r.number(entry.second, "errors." + name) * (rotation ? to_rad : 1.0);
    }
    apply_errors(model, eps);
  }
  return model;
}

ChainModel load_robot_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotFileError(path, 0, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_robot_text(buffer.str(), path);
}

}  // namespace kinegen
