#include "kinegen/io/robot_file.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <algorithm>
#include <regex>

#include <fmt/format.h>

#include "calibrated_read_back.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/internal/yaml_reader.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/ur_kinematics.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace kinegen {

namespace {

using Reader = YamlReader<RobotFileError>;

void read_name_and_units(const Reader& r, const YAML::Node& root, ChainModel& model) {
  const YAML::Node name = r.required(root, "", "name");
  model.name = r.text(name, "name");
  if (!is_robot_name(model.name)) {
    r.fail(name, "name", "must be a lower-case identifier ([a-z][a-z0-9_]*), got '" + model.name + "'");
  }
  if (root["description"]) model.description = r.text(root["description"], "description");
  const YAML::Node units = r.required(root, "", "units");
  r.expect_map(units, "units", {"length", "angle"});
  model.length_unit = r.choice<LengthUnit>(r.required(units, "units", "length"), "units.length",
                                           {{"mm", LengthUnit::Millimetre}, {"m", LengthUnit::Metre}});
  model.file_angle_unit = r.choice<AngleUnit>(r.required(units, "units", "angle"), "units.angle",
                                              {{"deg", AngleUnit::Degree}, {"rad", AngleUnit::Radian}});
  model.convention = r.choice<DhConvention>(r.required(root, "", "convention"), "convention",
                                            {{"standard_dh", DhConvention::Standard}, {"modified_dh", DhConvention::Modified}});
}

// The file's units as the limits need them: the largest length and angle
// (limits.hpp) in the numbers the file writes.
struct Units {
  double to_rad = 1;
  double max_length = limits::kMaxLengthMetres;
  double max_angle = limits::kMaxAngle;
  std::string length, angle;
};

Units units_of(const ChainModel& model) {
  Units u;
  const bool mm = model.length_unit == LengthUnit::Millimetre;
  u.max_length = limits::max_length(mm ? 1e-3 : 1.0);
  u.length = mm ? "mm" : "m";
  const bool deg = model.file_angle_unit == AngleUnit::Degree;
  u.to_rad = deg ? M_PI / 180.0 : 1.0;
  u.max_angle = limits::kMaxAngle / u.to_rad;
  u.angle = deg ? "deg" : "rad";
  return u;
}

double length(const Reader& r, const YAML::Node& node, const std::string& key, const Units& u) {
  return r.bounded(node, key, u.max_length, u.length);
}
double angle(const Reader& r, const YAML::Node& node, const std::string& key, const Units& u) {
  return r.bounded(node, key, u.max_angle, u.angle) * u.to_rad;
}

Eigen::Vector3d triple(const Reader& r, const YAML::Node& node, const std::string& key, const Units& u, bool angles) {
  if (!node.IsSequence() || node.size() != 3) r.fail(node, key, "expected a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    v[i] = angles ? angle(r, node[i], k, u) : length(r, node[i], k, u);
  }
  return v;
}

Eigen::Isometry3d read_transform(const Reader& r, const YAML::Node& root, const char* key, const Units& u) {
  const YAML::Node node = root[key];
  if (!node) return Eigen::Isometry3d::Identity();
  r.expect_map(node, key, {"xyz", "rpy"});
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  if (node["xyz"]) xyz = triple(r, node["xyz"], std::string(key) + ".xyz", u, false);
  if (node["rpy"]) rpy = triple(r, node["rpy"], std::string(key) + ".rpy", u, true);
  return xyz_rpy(xyz, rpy);
}

// Standard DH: A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Modified (Craig):
// A = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), row i holding alpha_{i-1}, a_{i-1}.
// The joint variable adds to theta (revolute) or to d (prismatic).
void place_dh_joint(Joint& joint, const DhRow& row, bool standard) {
  if (joint.type == JointType::Revolute) {
    joint.offset = row.theta;
    joint.before = standard ? Eigen::Isometry3d::Identity() : rot_x(row.alpha) * translation(row.a, 0, 0);
    joint.after = standard ? translation(0, 0, row.d) * translation(row.a, 0, 0) * rot_x(row.alpha) : translation(0, 0, row.d);
  } else {
    joint.offset = row.d;
    joint.before = standard ? rot_z(row.theta) : rot_x(row.alpha) * translation(row.a, 0, 0) * rot_z(row.theta);
    joint.after = standard ? translation(row.a, 0, 0) * rot_x(row.alpha) : Eigen::Isometry3d::Identity();
  }
}

// A joint's name is text (no control characters: a YAML escape can give them)
// and names one joint: URDF, IK preferences and messages name joints by it.
void check_joint_name(const Reader& r, const YAML::Node& node, const std::string& key, const std::string& name,
                      const ChainModel& model) {
  if (name.empty()) r.fail(node, key, "must not be empty");
  if (std::any_of(name.begin(), name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7F; })) {
    r.fail(node, key, "control characters are not allowed in a joint name");
  }
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    if (model.joints[k].name == name) {
      r.fail(node, key,
             "'" + name + "' is already the name of joint " + std::to_string(k + 1) + " (each joint needs its own name)");
    }
  }
}

void read_joint(const Reader& r, const YAML::Node& j, std::size_t i, const Units& u, ChainModel& model) {
  const std::string key = "joints[" + std::to_string(i) + "]";
  r.expect_map(j, key, {"name", "type", "a", "d", "alpha", "theta", "limits"});
  Joint joint;
  joint.source_line = Reader::line_of(j);
  joint.name = j["name"] ? r.text(j["name"], key + ".name") : "joint" + std::to_string(i + 1);
  check_joint_name(r, j["name"] ? j["name"] : j, key + ".name", joint.name, model);
  joint.type = r.choice<JointType>(r.required(j, key, "type"), key + ".type",
                                   {{"revolute", JointType::Revolute}, {"prismatic", JointType::Prismatic}});
  DhRow row;
  row.a = length(r, r.required(j, key, "a"), key + ".a", u);
  row.d = length(r, r.required(j, key, "d"), key + ".d", u);
  row.alpha = angle(r, r.required(j, key, "alpha"), key + ".alpha", u);
  row.theta = angle(r, r.required(j, key, "theta"), key + ".theta", u);
  const YAML::Node range = r.required(j, key, "limits");
  if (!range.IsSequence() || range.size() != 2) r.fail(range, key + ".limits", "expected [min, max]");
  const bool revolute = joint.type == JointType::Revolute;
  for (int end = 0; end < 2; ++end) {
    const std::string k = key + ".limits[" + std::to_string(end) + "]";
    const double value = revolute ? angle(r, range[end], k, u) : length(r, range[end], k, u);
    (end == 0 ? joint.lower : joint.upper) = value;
  }
  if (joint.lower > joint.upper) r.fail(range, key + ".limits", "min is greater than max");
  place_dh_joint(joint, row, model.convention == DhConvention::Standard);
  model.dh.push_back(row);
  model.joints.push_back(joint);
}

void read_joints(const Reader& r, const YAML::Node& root, const Units& u, ChainModel& model) {
  const YAML::Node joints = r.required(root, "", "joints");
  if (!joints.IsSequence()) r.fail(joints, "joints", "expected a list of joints");
  if (joints.size() == 0) r.fail(joints, "joints", "a robot needs at least one joint");
  if (joints.size() > static_cast<std::size_t>(limits::kMaxJoints)) {
    r.fail(joints, "joints", fmt::format("{} joints: at most {} are supported", joints.size(), limits::kMaxJoints));
  }
  for (std::size_t i = 0; i < joints.size(); ++i) read_joint(r, joints[i], i, u, model);
}

// A calibrated robot: identified error parameters by name, translations in
// the file's length unit, rotations in its angle unit; unnamed ones are 0.
// Its values (the `errors` section, or the `registration` one: `section`).
Eigen::VectorXd read_error_values(const Reader& r, const YAML::Node& errors, const Units& u, const ChainModel& model,
                                  const std::string& section) {
  if (!errors.IsMap()) r.fail(errors, section, "expected a mapping of error parameters (eps_x0: value, ...)");
  r.expect_unique_keys(errors, section);
  const int count = error_parameter_count(model.dof());
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(count);
  for (const auto& entry : errors) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "";
    int index = -1;
    for (int i = 0; i < count; ++i) {
      if (error_parameter_name(i) == name) index = i;
    }
    if (index < 0) {
      r.fail(entry.first, section + "." + name,
             "unknown error parameter (this robot has eps_x0 ... " + error_parameter_name(count - 1) + ")");
    }
    const std::string key = section + "." + name;
    eps[index] = is_rotation_parameter(index) ? angle(r, entry.second, key, u) : length(r, entry.second, key, u);
  }
  return eps;
}

// An exported file's `joint_offsets` (kinegen export: the calibration's joint
// zero offsets, already in its kinematics, for a controller that takes offsets
// alone): one number per joint, checked and not applied again.
void read_joint_offsets(const Reader& r, const YAML::Node& offsets, const Units& u, const ChainModel& model) {
  if (!offsets.IsSequence() || static_cast<int>(offsets.size()) != model.dof()) {
    r.fail(offsets, "joint_offsets", "expected a list of " + std::to_string(model.dof()) + " numbers, one per joint");
  }
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const std::string key = "joint_offsets[" + std::to_string(i) + "]";
    model.joints[i].type == JointType::Revolute ? angle(r, offsets[i], key, u) : length(r, offsets[i], key, u);
  }
}

// Non-geometric joint terms of a calibrated robot: lists of one number per joint.
void read_joint_terms(const Reader& r, const YAML::Node& node, ChainModel& model) {
  r.expect_map(node, "joint_terms", {"compliance", "sine", "cosine"});
  const std::size_t n = static_cast<std::size_t>(model.dof());
  auto read = [&](const char* name, Eigen::VectorXd& out) {
    const YAML::Node list = node[name];
    if (!list) return;
    const std::string key = std::string("joint_terms.") + name;
    if (!list.IsSequence() || list.size() != n)
      r.fail(list, key, "expected a list of " + std::to_string(n) + " numbers (one per joint)");
    out.resize(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      out[static_cast<Eigen::Index>(i)] = r.bounded(list[i], key + "[" + std::to_string(i) + "]", 1e3, "");
  };
  read("compliance", model.joint_terms.compliance);
  read("sine", model.joint_terms.sine);
  read("cosine", model.joint_terms.cosine);
  for (const char* name : {"sine", "cosine"}) {
    const Eigen::VectorXd& v = std::string(name) == "sine" ? model.joint_terms.sine : model.joint_terms.cosine;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (v[i] != 0 && model.joints[static_cast<std::size_t>(i)].type == JointType::Prismatic) {
        r.fail(node[name][static_cast<std::size_t>(i)], std::string("joint_terms.") + name + "[" + std::to_string(i) + "]",
               "joint " + std::to_string(i + 1) + " is prismatic: harmonics are for revolute joints (give 0)");
      }
    }
  }
}

void read_ik(const Reader& r, const YAML::Node& ik, ChainModel& model) {
  r.expect_map(ik, "ik", {"prefer", "free_joint"});
  if (const YAML::Node free = ik["free_joint"]) {
    const double n = r.bounded(free, "ik.free_joint", 1e3, "");
    if (n != std::floor(n) || n < 1 || n > static_cast<double>(model.dof())) {
      r.fail(free, "ik.free_joint",
             fmt::format("expected a joint number from 1 to {}, got {}", model.dof(), r.text(free, "ik.free_joint")));
    }
    model.ik_free_joint = static_cast<int>(n) - 1;
  }
  const YAML::Node prefer = ik["prefer"];
  if (!prefer) return;
  if (!prefer.IsSequence()) r.fail(prefer, "ik.prefer", "expected a list, e.g. [elbow_up]");
  for (std::size_t i = 0; i < prefer.size(); ++i) {
    const std::string key = "ik.prefer[" + std::to_string(i) + "]";
    const std::optional<IkPreference> p = ik_preference_from_string(r.text(prefer[i], key));
    if (!p) r.fail(prefer[i], key, "unknown IK preference (allowed: " + std::string(kIkPreferenceWords) + ")");
    model.ik_preferences.push_back(*p);
  }
}

// A calibrated file's `nominal_hash` (the geometry_hash of the arm it was
// identified on), or the hash of the file's own chain before its errors.
std::string read_nominal_hash(const Reader& r, const YAML::Node& node, const ChainModel& model) {
  if (!node) return geometry_hash(model);
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos) {
    r.fail(node, "nominal_hash", "expected 16 hex digits (written by kinegen calibrate), got '" + text.substr(0, 40) + "'");
  }
  return text;
}

// UR's calibration file (ur_description's config/<arm>/default_kinematics.yaml,
// what ur_calibration writes): each joint's origin (x, y, z in m; roll, pitch,
// yaw in rad, fixed axes) from the previous link, every joint about its z;
// base_link is the controller's base turned by pi about z (ur_description's
// base_link-base_link_inertia), tool0 is wrist_3_link (its flange joints cancel).
void read_ur_kinematics(const Reader& r, const YAML::Node& root, ChainModel& model) {
  const YAML::Node k = root["kinematics"];
  const char* names[] = {"shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"};
  const char* joint_names[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                               "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  r.expect_map(k, "kinematics", {"shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3", "hash"});
  const std::string hash = r.text(r.required(k, "kinematics", "hash"), "kinematics.hash");
  if (!is_ur_hash(hash))
    r.fail(k["hash"], "kinematics.hash", "expected calib_<digits> (UR's calibration checksum), got '" + hash.substr(0, 40) + "'");
  model.length_unit = LengthUnit::Metre;
  model.file_angle_unit = AngleUnit::Radian;
  const Units u = units_of(model);
  model.base = xyz_rpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, M_PI));
  for (int i = 0; i < 6; ++i) {
    const std::string key = std::string("kinematics.") + names[i];
    const YAML::Node j = r.required(k, "kinematics", names[i]);
    r.expect_map(j, key, {"x", "y", "z", "roll", "pitch", "yaw"});
    Eigen::Vector3d xyz, rpy;
    for (int c = 0; c < 3; ++c) {
      const char* t[] = {"x", "y", "z"};
      const char* a[] = {"roll", "pitch", "yaw"};
      xyz[c] = length(r, r.required(j, key, t[c]), key + "." + t[c], u);
      rpy[c] = angle(r, r.required(j, key, a[c]), key + "." + a[c], u);
    }
    Joint joint;
    joint.name = joint_names[i];
    joint.type = JointType::Revolute;
    joint.source_line = Reader::line_of(j);
    joint.before = xyz_rpy(xyz, rpy);
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.lower = -2 * M_PI;  // ur_description's joint_limits.yaml: +-2 pi (the elbow's +-pi on some arms)
    joint.upper = 2 * M_PI;
    model.joints.push_back(joint);
  }
  std::string stem = std::filesystem::path(r.path()).stem().string();
  for (char& c : stem) c = std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  model.name = stem.empty() || !std::isalpha(static_cast<unsigned char>(stem[0])) ? "ur_" + stem : stem;
  model.description = "UR calibration file (" + hash + ")";
}

}  // namespace

bool is_robot_name(const std::string& name) {
  static const std::regex identifier("[a-z][a-z0-9_]*");
  return std::regex_match(name, identifier);
}

bool is_urdf_path(const std::string& path) {
  if (path.size() < 5) return false;
  std::string suffix = path.substr(path.size() - 5);
  for (char& c : suffix) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return suffix == ".urdf";
}

ChainModel load_chain(const std::string& path, const std::string& base, const std::string& tip, bool loop) {
  if (loop && !is_urdf_path(path))
    throw RobotFileError(path, 0, 0, "--loop", "a loop is between two links of a URDF tree, and this file is not a .urdf file");
  if (loop) return load_urdf_loop(path, base, tip);
  if (is_urdf_path(path)) return load_urdf_file(path, base, tip);
  if (!base.empty() || !tip.empty()) {
    throw RobotFileError(path, 0, 0, "base/tip", "they name a URDF chain, and this file is not a .urdf file");
  }
  return load_robot_file(path);
}

ChainModel parse_robot_text(const std::string& text, const std::string& path, const std::string& base, const std::string& tip,
                            bool loop) {
  if (loop) return parse_urdf_loop(text, path, base, tip);
  if (!base.empty() || !tip.empty()) return parse_urdf_text(text, path, base, tip);
  return parse_robot_text(text, path);
}

ChainModel parse_robot_text(const std::string& source, const std::string& path) {
  if (source.size() > limits::kMaxRobotFileBytes) {
    throw RobotFileError(path, 0, 0, "",
                         fmt::format("the file has {} bytes; robot files may have at most {} MiB", source.size(),
                                     limits::kMaxRobotFileBytes >> 20));
  }
  if (is_urdf_path(path)) return parse_urdf_text(source, path);
  const Reader r(path);
  const YAML::Node root = r.load(source);
  ChainModel model;
  model.source_path = path;
  model.source_text = source;
  if (root.IsMap() && root["kinematics"]) {
    r.expect_map(root, "", {"kinematics", "errors", "joint_terms", "nominal_hash", "registration", "joint_offsets"});
    read_ur_kinematics(r, root, model);
  } else {
    r.expect_map(root, "",
                 {"name", "description", "units", "convention", "joints", "base", "tool", "ik", "errors", "joint_terms",
                  "nominal_hash", "registration", "joint_offsets"});
    read_name_and_units(r, root, model);
    const Units u = units_of(model);
    model.base = read_transform(r, root, "base", u);
    model.tool = read_transform(r, root, "tool", u);
    read_joints(r, root, u, model);
    if (const YAML::Node ik = root["ik"]) read_ik(r, ik, model);
  }
  model.nominal_hash = read_nominal_hash(r, root["nominal_hash"], model);
  if (const YAML::Node errors = root["errors"])
    apply_errors(model, read_error_values(r, errors, units_of(model), model, "errors"));
  if (const YAML::Node registration = root["registration"])
    read_error_values(r, registration, units_of(model), model, "registration");
  if (const YAML::Node offsets = root["joint_offsets"]) read_joint_offsets(r, offsets, units_of(model), model);
  if (const YAML::Node terms = root["joint_terms"]) {
    read_joint_terms(r, terms, model);
    for (const auto& entry : root) {
      if (entry.first.Scalar() == "joint_terms") model.joint_terms.source_line = Reader::line_of(entry.first);
    }
  }
  return model;
}

std::optional<Eigen::VectorXd> registration_of(const ChainModel& model) {
  if (model.urdf_loop) return loop_registration(model);
  if (!model.urdf_tip.empty()) return calibrated_detail::chain_registration(model);
  if (!model.urdf_tip.empty() || model.source_text.empty() || is_urdf_path(model.source_path)) return std::nullopt;
  const Reader r(model.source_path);
  const YAML::Node root = r.load(model.source_text);
  const YAML::Node registration = root.IsMap() ? root["registration"] : YAML::Node();
  if (!registration) return std::nullopt;
  return read_error_values(r, registration, units_of(model), model, "registration");
}

ChainModel load_robot_file(const std::string& path) {
  return parse_robot_text(read_input_file<RobotFileError>(path, limits::kMaxRobotFileBytes, "robot file"), path);
}

}  // namespace kinegen
