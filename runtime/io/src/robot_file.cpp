#include "kinegen/io/robot_file.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "kinegen/core/error_model.hpp"
#include "kinegen/core/yaml_reader.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace kinegen {

namespace {

using Reader = YamlReader<RobotFileError>;

void read_name_and_units(const Reader& r, const YAML::Node& root, ChainModel& model) {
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
  model.convention = r.choice<DhConvention>(
      r.required(root, "", "convention"), "convention",
      {{"standard_dh", DhConvention::Standard}, {"modified_dh", DhConvention::Modified}});
}

Eigen::Isometry3d read_transform(const Reader& r, const YAML::Node& root, const char* key, double to_rad) {
  const YAML::Node node = root[key];
  if (!node) return Eigen::Isometry3d::Identity();
  r.expect_map(node, key, {"xyz", "rpy"});
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  if (node["xyz"]) xyz = r.vector3(node["xyz"], std::string(key) + ".xyz");
  if (node["rpy"]) rpy = r.vector3(node["rpy"], std::string(key) + ".rpy") * to_rad;
  return xyz_rpy(xyz, rpy);
}

// Standard DH: A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Modified (Craig):
// A = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), row i holding alpha_{i-1}, a_{i-1}.
// The joint variable adds to theta (revolute) or to d (prismatic).
void place_dh_joint(Joint& joint, const DhRow& row, bool standard) {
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
}

void read_joint(const Reader& r, const YAML::Node& j, std::size_t i, double to_rad, ChainModel& model) {
  const std::string key = "joints[" + std::to_string(i) + "]";
  r.expect_map(j, key, {"name", "type", "a", "d", "alpha", "theta", "limits"});
  Joint joint;
  joint.source_line = Reader::line_of(j);
  joint.name = j["name"] ? r.text(j["name"], key + ".name") : "joint" + std::to_string(i + 1);
  joint.type = r.choice<JointType>(r.required(j, key, "type"), key + ".type",
                                   {{"revolute", JointType::Revolute}, {"prismatic", JointType::Prismatic}});
  DhRow row;
  row.a = r.number(r.required(j, key, "a"), key + ".a");
  row.d = r.number(r.required(j, key, "d"), key + ".d");
  row.alpha = r.number(r.required(j, key, "alpha"), key + ".alpha") * to_rad;
  row.theta = r.number(r.required(j, key, "theta"), key + ".theta") * to_rad;
  const YAML::Node limits = r.required(j, key, "limits");
  if (!limits.IsSequence() || limits.size() != 2) r.fail(limits, key + ".limits", "expected [min, max]");
  const double unit = joint.type == JointType::Revolute ? to_rad : 1.0;
  joint.lower = r.number(limits[0], key + ".limits[0]") * unit;
  joint.upper = r.number(limits[1], key + ".limits[1]") * unit;
  if (joint.lower > joint.upper) r.fail(limits, key + ".limits", "min is greater than max");
  place_dh_joint(joint, row, model.convention == DhConvention::Standard);
  model.dh.push_back(row);
  model.joints.push_back(joint);
}

void read_joints(const Reader& r, const YAML::Node& root, double to_rad, ChainModel& model) {
  const YAML::Node joints = r.required(root, "", "joints");
  if (!joints.IsSequence()) r.fail(joints, "joints", "expected a list of joints");
  if (joints.size() == 0) r.fail(joints, "joints", "a robot needs at least one joint");
  if (joints.size() > 32) r.fail(joints, "joints", "more than 32 joints is not supported");
  for (std::size_t i = 0; i < joints.size(); ++i) read_joint(r, joints[i], i, to_rad, model);
}

// A calibrated robot: identified error parameters by name, translations in
// the file's length unit, rotations in its angle unit; unnamed ones are 0.
void read_errors(const Reader& r, const YAML::Node& errors, double to_rad, ChainModel& model) {
  if (!errors.IsMap()) r.fail(errors, "errors", "expected a mapping of error parameters (eps_x0: value, ...)");
  const int count = error_parameter_count(model.dof());
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(count);
  for (const auto& entry : errors) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "";
    int index = -1;
    for (int i = 0; i < count; ++i) {
      if (error_parameter_name(i) == name) index = i;
    }
    if (index < 0) {
      r.fail(entry.first, "errors." + name,
             "unknown error parameter (this robot has eps_x0 ... " + error_parameter_name(count - 1) + ")");
    }
    eps[index] = r.number(entry.second, "errors." + name) * (is_rotation_parameter(index) ? to_rad : 1.0);
  }
  apply_errors(model, eps);
}

void read_ik(const Reader& r, const YAML::Node& ik, ChainModel& model) {
  r.expect_map(ik, "ik", {"prefer"});
  const YAML::Node prefer = ik["prefer"];
  if (!prefer) return;
  if (!prefer.IsSequence()) r.fail(prefer, "ik.prefer", "expected a list, e.g. [elbow_up]");
  for (std::size_t i = 0; i < prefer.size(); ++i) {
    const std::string key = "ik.prefer[" + std::to_string(i) + "]";
    const std::optional<IkPreference> p = parse_ik_preference(r.text(prefer[i], key));
    if (!p) r.fail(prefer[i], key, "unknown IK preference (allowed: " + std::string(kIkPreferenceWords) + ")");
    model.ik_preferences.push_back(*p);
  }
}

}  // namespace

ChainModel parse_robot_text(const std::string& source, const std::string& path) {
  if (path.size() > 5 && path.compare(path.size() - 5, 5, ".urdf") == 0) return parse_urdf_text(source, path);
  const Reader r(path);
  const YAML::Node root = r.load(source);
  r.expect_map(root, "", {"name", "description", "units", "convention", "joints", "base", "tool", "ik", "errors"});
  ChainModel model;
  model.source_path = path;
  model.source_text = source;
  read_name_and_units(r, root, model);
  const double to_rad = model.file_angle_unit == AngleUnit::Degree ? M_PI / 180.0 : 1.0;
  model.base = read_transform(r, root, "base", to_rad);
  model.tool = read_transform(r, root, "tool", to_rad);
  read_joints(r, root, to_rad, model);
  if (const YAML::Node ik = root["ik"]) read_ik(r, ik, model);
  if (const YAML::Node errors = root["errors"]) read_errors(r, errors, to_rad, model);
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
