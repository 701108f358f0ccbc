#include "kinegen/io/urdf_file.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fmt/format.h>
#include <algorithm>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>

#include "urdf_chain.hpp"
#include "urdf_origin.hpp"
#include "urdf_text_edit.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen {

namespace {

// The checks urdfdom does not make (or makes only by leaking memory or
// silently), with the element's line: the size limits, a link with two
// parents, a cycle of joints. (Mimic joints are refused only in the chosen
// chain: chain_joints.)

int line_in(const std::map<std::string, int>& lines, const std::string& name) {
  const auto it = lines.find(name);
  return it == lines.end() ? 0 : it->second;
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* value = e ? e->Attribute(name) : nullptr;
  return value ? value : "";
}

void check_value(double value, double max, const char* unit, const std::string& path, int line, const std::string& key) {
  const std::string problem = limits::range_problem(value, max, unit);
  if (!problem.empty()) throw RobotFileError(path, line, 0, key, fmt::format("{}, got {}", problem, value));
}

// What urdfdom would refuse with an unlocated message or accept silently: an
// origin that is not three finite numbers in range, a revolute or prismatic
// joint without <limit>.
void check_joint_element(const tinyxml2::XMLElement* e, const std::string& path, const std::string& key) {
  const int line = e->GetLineNum();
  const std::optional<urdf_origin::Origin> o = urdf_origin::read(e);
  if (!o) throw RobotFileError(path, line, 0, key + ".origin", "xyz and rpy must be three numbers each");
  for (double v : o->xyz) check_value(v, limits::kMaxLengthMetres, "m", path, line, key + ".origin.xyz");
  for (double v : o->rpy) check_value(v, limits::kMaxAngle, "rad", path, line, key + ".origin.rpy");
  const std::string type = attribute(e, "type");
  if ((type == "revolute" || type == "prismatic") && !e->FirstChildElement("limit")) {
    throw RobotFileError(path, line, 0, key + ".limit", "missing (required for revolute and prismatic joints)");
  }
}

UrdfLines check_structure(const tinyxml2::XMLElement* robot, const std::string& path) {
  UrdfLines lines;
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::size_t elements = 0;
  for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag != "link" && tag != "joint") continue;
    if (++elements > limits::kMaxUrdfElements) {
      throw RobotFileError(path, e->GetLineNum(), 0, "robot",
                           fmt::format("more than {} <link> and <joint> elements are not supported", limits::kMaxUrdfElements));
    }
    const std::string name = attribute(e, "name");
    if (tag == "link") {
      lines.link.emplace(name, e->GetLineNum());
      continue;
    }
    lines.joint.emplace(name, e->GetLineNum());
    const std::string key = fmt::format("joint '{}'", name);
    check_joint_element(e, path, key);
    const std::string parent = attribute(e->FirstChildElement("parent"), "link");
    const std::string child = attribute(e->FirstChildElement("child"), "link");
    if (!child.empty() && !parent_of.emplace(child, parent).second) {
      throw RobotFileError(path, e->GetLineNum(), 0, key,
                           fmt::format("link '{}' already has a parent joint (a URDF is a tree)", child));
    }
  }
  for (const auto& [start, ignored] : parent_of) {
    std::string link = start;
    for (std::size_t steps = 0; parent_of.count(link); ++steps) {
      link = parent_of.at(link);
      if (steps > parent_of.size()) {
        throw RobotFileError(path, line_in(lines.link, start), 0, fmt::format("link '{}'", start),
                             "its joints form a cycle (a URDF is a tree)");
      }
    }
  }
  return lines;
}

// <kinegen free_joint="NAME"/>: the movable joint a 7-joint arm's closed-form IK holds.
void read_free_joint(const tinyxml2::XMLElement* robot, const std::string& path, ChainModel& model) {
  const auto* k = robot->FirstChildElement("kinegen");
  if (!k || !k->Attribute("free_joint")) return;
  const std::string name = attribute(k, "free_joint");
  std::string names;
  for (int i = 0; i < model.dof(); ++i) {
    if (model.joints[i].name == name) {
      model.ik_free_joint = i;
      return;
    }
    names += (names.empty() ? "" : ", ") + model.joints[i].name;
  }
  throw RobotFileError(path, k->GetLineNum(), 0, "kinegen.free_joint",
                       "'" + name + "' is not a movable joint of the chain (its joints: " + names + ")");
}

// The chain's name, base and tip and IK preferences from --base/--tip or the
// <kinegen base tip prefer/> element.
void read_kinegen_element(const tinyxml2::XMLElement* robot, const std::string& path, ChainModel& model) {
  if (const auto* k = robot->FirstChildElement("kinegen")) {
    if (model.urdf_base.empty()) model.urdf_base = attribute(k, "base");
    // kinegen's calibrated URDF of a chain that ends at a movable joint carries
    // E_n on a new link <tip>_calibrated: the chain to the tip reads on to it.
    if (k->Attribute("nominal_hash") && attribute(k, "tip") == model.urdf_tip + "_calibrated") model.urdf_tip.clear();
    if (model.urdf_tip.empty()) model.urdf_tip = attribute(k, "tip");
    std::stringstream words(attribute(k, "prefer"));
    for (std::string word; words >> word;) {
      const std::optional<IkPreference> p = ik_preference_from_string(word);
      if (!p) {
        throw RobotFileError(path, k->GetLineNum(), 0, "kinegen.prefer",
                             "unknown IK preference '" + word + "' (allowed: " + kIkPreferenceWords + ")");
      }
      model.ik_preferences.push_back(*p);
    }
    if (k->Attribute("nominal_hash")) {
      const std::string hash = attribute(k, "nominal_hash");
      if (hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos) {
        throw RobotFileError(path, k->GetLineNum(), 0, "kinegen.nominal_hash",
                             "expected 16 hex digits (written by kinegen calibrate), got '" + hash.substr(0, 40) + "'");
      }
      model.nominal_hash = hash;
    }
  }
  if (model.urdf_base.empty() || model.urdf_tip.empty()) {
    throw RobotFileError(path, robot->GetLineNum(), 0, "kinegen",
                         "name the chain: its base and tip links (or a <kinegen base=\"...\" tip=\"...\"/> element)");
  }
}

// The joints from the base to the tip, base first.
Eigen::Isometry3d origin_of(const tinyxml2::XMLElement* element) { return urdf_origin::read(element)->pose(); }

// XML requires every '&' outside comments and CDATA to start an entity;
// tinyxml2 accepts a bare one and reads it differently from how it writes it back.
void expect_entities(const std::string& source, const std::string& path) {
  static const std::regex entity("&(amp|lt|gt|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);");
  const std::string text = urdf_edit::masked(source);
  for (std::size_t at = text.find('&'); at != std::string::npos; at = text.find('&', at + 1)) {
    std::smatch m;
    const std::string rest = text.substr(at, 12);
    if (!std::regex_search(rest, m, entity, std::regex_constants::match_continuous)) {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      throw RobotFileError(path, line, 0, "", "malformed XML: an '&' that does not start an entity (write &amp;)");
    }
  }
}

// <kinegen_joint_terms compliance="..." sine="..." cosine="..." lever="..."/>:
// one decimal number per joint each, the lever 6(n+1), nothing else (a typo
// must not drop a calibration).
void check_joint_terms_element(const tinyxml2::XMLElement* e, const std::string& path) {
  const std::string where = "kinegen_joint_terms";
  if (e->NextSiblingElement("kinegen_joint_terms")) {
    throw RobotFileError(path, e->NextSiblingElement("kinegen_joint_terms")->GetLineNum(), 0, where,
                         "a second element (give one)");
  }
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name != "compliance" && name != "sine" && name != "cosine" && name != "lever") {
      throw RobotFileError(path, e->GetLineNum(), 0, where + "." + name,
                           "unknown attribute (expected compliance, sine, cosine, lever)");
    }
  }
  if (e->FirstChild()) throw RobotFileError(path, e->GetLineNum(), 0, where, "the element takes attributes only, no content");
}

// lever="x y z roll pitch yaw ...": the nominal chain the terms' lever arms are
// taken on (JointTerms::lever), each movable joint's origin in the frame of the
// movable joint before it (the fixed joints between composed), then the tip's
// (m, rad), as kinegen's calibrated URDF writes it (calibrated_file.hpp).
void read_lever(const tinyxml2::XMLElement* e, const std::string& path, ChainModel& model) {
  const char* text = e->Attribute("lever");
  if (!text) return;
  const std::string key = "kinegen_joint_terms.lever";
  std::istringstream in(text);
  std::vector<double> v;
  for (std::string word; in >> word;) {
    char* end = nullptr;
    v.push_back(std::strtod(word.c_str(), &end));
    if (*end != '\0' || !std::isfinite(v.back()) || std::abs(v.back()) > limits::kMaxLengthMetres) {
      throw RobotFileError(path, e->GetLineNum(), 0, key, "'" + word + "' is not a number in range");
    }
  }
  if (v.size() != 6 * (model.joints.size() + 1)) {
    throw RobotFileError(path, e->GetLineNum(), 0, key,
                         fmt::format("expected {} numbers (x y z roll pitch yaw of each of the {} "
                                     "joints and of the tip), got {}",
                                     6 * (model.dof() + 1), model.dof(), v.size()));
  }
  for (std::size_t k = 0; k < v.size(); k += 6) {
    model.joint_terms.lever.push_back(xyz_rpy({v[k], v[k + 1], v[k + 2]}, {v[k + 3], v[k + 4], v[k + 5]}));
  }
}

void read_joint_terms(const tinyxml2::XMLElement* robot, const std::string& path, ChainModel& model) {
  const auto* e = robot->FirstChildElement("kinegen_joint_terms");
  if (!e) return;
  check_joint_terms_element(e, path);
  static const std::regex decimal(R"([+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?)");
  auto read = [&](const char* name, Eigen::VectorXd& out) {
    const char* text = e->Attribute(name);
    if (!text) return;
    std::istringstream in(text);
    std::vector<double> values;
    for (std::string word; in >> word;) {
      values.push_back(std::regex_match(word, decimal) ? std::strtod(word.c_str(), nullptr) : NAN);
      if (!std::isfinite(values.back()) || std::abs(values.back()) > 1e3) {
        throw RobotFileError(path, e->GetLineNum(), 0, std::string("kinegen_joint_terms.") + name,
                             "'" + word + "' is not a decimal number up to 1e3");
      }
      const std::size_t joint = values.size() - 1;
      if (std::string(name) != "compliance" && values.back() != 0 && joint < model.joints.size() &&
          model.joints[joint].type == JointType::Prismatic) {
        throw RobotFileError(path, e->GetLineNum(), 0, std::string("kinegen_joint_terms.") + name,
                             "joint " + std::to_string(joint + 1) + " is prismatic: harmonics are for revolute joints (give 0)");
      }
    }
    if (static_cast<int>(values.size()) != model.dof()) {
      throw RobotFileError(path, e->GetLineNum(), 0, std::string("kinegen_joint_terms.") + name,
                           fmt::format("expected {} numbers (one per joint), got {}", model.dof(), values.size()));
    }
    out = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  };
  read("compliance", model.joint_terms.compliance);
  read("sine", model.joint_terms.sine);
  read("cosine", model.joint_terms.cosine);
  model.joint_terms.source_line = e->GetLineNum();
  read_lever(e, path, model);
}

// A '<' followed by a blank starts no tag: tinyxml2 reads one anyway,
// urdfdom's XML parser does not, so the two would see different robots.
void expect_tags(const std::string& text, const std::string& path) {
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at);
      if (at == std::string::npos) return;
      continue;
    }
    if (at + 1 < text.size() && std::isspace(static_cast<unsigned char>(text[at + 1]))) {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      throw RobotFileError(path, line, 0, "", "malformed XML: '<' followed by a blank (a tag starts with '<name')");
    }
  }
}

// Our origin (from the XML's numbers) must be urdfdom's (from its quaternion):
// anything else means the two parsers read the file differently.
void expect_same_origin(const Eigen::Isometry3d& ours, const urdf::Pose& theirs, const std::string& path, int line,
                        const std::string& key) {
  const Eigen::Vector3d p(theirs.position.x, theirs.position.y, theirs.position.z);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(theirs.rotation.w, theirs.rotation.x, theirs.rotation.y, theirs.rotation.z).normalized().toRotationMatrix();
  if ((ours.translation() - p).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, p.norm()) ||
      (ours.linear() - R).cwiseAbs().maxCoeff() > 1e-9) {
    throw RobotFileError(path, line, 0, key + ".origin",
                         "urdfdom reads this origin differently from the XML's own numbers "
                         "(malformed or unusual XML)");
  }
}

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf_quietly(const std::string& text, std::string* errors) {
  struct Collector : console_bridge::OutputHandler {
    std::string errors;
    void log(const std::string& message, console_bridge::LogLevel level, const char*, int) override {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + message;
    }
  };
  static std::mutex one_at_a_time;  // console_bridge's handler is global
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  Collector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  if (errors) *errors = collector.errors;
  return model;
}

std::vector<urdf::JointConstSharedPtr> chain_joints(const urdf::ModelInterface& urdf_model, const UrdfLines& lines,
                                                    const std::string& base, const std::string& tip, const std::string& path) {
  const auto tip_link = urdf_model.getLink(tip);
  if (!tip_link) throw RobotFileError(path, 0, 0, "tip", fmt::format("no link named '{}' in the file", tip));
  if (!urdf_model.getLink(base)) throw RobotFileError(path, 0, 0, "base", fmt::format("no link named '{}' in the file", base));
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = tip_link; link->name != base;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      throw RobotFileError(path, line_in(lines.link, tip), 0, fmt::format("link '{}'", tip),
                           fmt::format("is not below link '{}': the chain from the tip reaches the root '{}' without "
                                       "meeting the base",
                                       base, link->name));
    }
    if (joint->mimic) {
      throw RobotFileError(path, line_in(lines.joint, joint->name), 0, fmt::format("joint '{}'", joint->name),
                           fmt::format("mimic joints are not supported in the chain from '{}' to '{}' (this one mimics "
                                       "'{}'; the chain's joints must be independent, joints outside it may mimic)",
                                       base, tip, joint->mimic->joint_name));
    }
    joints.push_back(joint);
    link = urdf_model.getLink(joint->parent_link_name);
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

// One movable URDF joint as a chain joint (its origin composed after `pending`).
Joint movable_joint(const urdf::Joint& j, const Eigen::Isometry3d& origin, const std::string& path, int line) {
  const std::string key = fmt::format("joint '{}'", j.name);
  if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR) {
    throw RobotFileError(path, line, 0, key,
                         fmt::format("{} joints are not supported in a serial chain (revolute, continuous, prismatic "
                                     "or fixed only)",
                                     j.type == urdf::Joint::FLOATING ? "floating" : "planar"));
  }
  Joint joint;
  joint.name = j.name;
  joint.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
  joint.before = origin;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-12)
    throw RobotFileError(path, line, 0, key + ".axis", "the axis is zero or not finite");
  joint.axis = axis.normalized();
  if (j.type == urdf::Joint::CONTINUOUS) {
    joint.lower = -M_PI;
    joint.upper = M_PI;
  } else {
    if (!j.limits) throw RobotFileError(path, line, 0, key + ".limit", "missing (required for revolute and prismatic joints)");
    const bool prismatic = joint.type == JointType::Prismatic;
    const double max = prismatic ? limits::kMaxLengthMetres : limits::kMaxAngle;
    check_value(j.limits->lower, max, prismatic ? "m" : "rad", path, line, key + ".limit.lower");
    check_value(j.limits->upper, max, prismatic ? "m" : "rad", path, line, key + ".limit.upper");
    joint.lower = j.limits->lower;
    joint.upper = j.limits->upper;
    if (!(joint.lower < joint.upper)) {
      throw RobotFileError(path, line, 0, key + ".limit", fmt::format("lower {} is not below upper {}", joint.lower, joint.upper));
    }
  }
  joint.source_line = line;
  return joint;
}

UrdfDocument read_urdf_document(const std::string& text, const std::string& path) {
  if (text.size() > limits::kMaxRobotFileBytes) {
    throw RobotFileError(
        path, 0, 0, "",
        fmt::format("the file has {} bytes; robot files may have at most {} MiB", text.size(), limits::kMaxRobotFileBytes >> 20));
  }
  expect_utf8<RobotFileError>(text, path);
  expect_entities(text, path);
  expect_tags(text, path);
  UrdfDocument d;
  d.xml = std::make_unique<tinyxml2::XMLDocument>();
  if (d.xml->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw RobotFileError(path, d.xml->ErrorLineNum(), 0, "", fmt::format("malformed XML: {}", d.xml->ErrorStr()));
  }
  d.robot = d.xml->FirstChildElement("robot");
  if (!d.robot) throw RobotFileError(path, 1, 0, "robot", "not a URDF: no <robot> element");
  return d;
}

void read_urdf_model(UrdfDocument& d, const std::string& text, const std::string& path) {
  d.lines = check_structure(d.robot, path);
  std::string urdfdom_says;
  d.model = parse_urdf_quietly(text, &urdfdom_says);
  if (!d.model) {
    throw RobotFileError(path, 0, 0, "robot",
                         "urdfdom rejected the file: " + (urdfdom_says.empty() ? std::string("it gave no reason") : urdfdom_says));
  }
}

Eigen::Isometry3d checked_origin(const UrdfDocument& d, const urdf::Joint& j, const std::string& path) {
  const int line = line_in(d.lines.joint, j.name);
  const Eigen::Isometry3d origin = origin_of(urdf_origin::joint_element(d.robot, j.name));
  expect_same_origin(origin, j.parent_to_joint_origin_transform, path, line, fmt::format("joint '{}'", j.name));
  return origin;
}

int joint_line(const UrdfDocument& d, const std::string& name) { return line_in(d.lines.joint, name); }
int link_line(const UrdfDocument& d, const std::string& name) { return line_in(d.lines.link, name); }

ChainModel parse_urdf_text(const std::string& text, const std::string& path, const std::string& base_name,
                           const std::string& tip_name) {
  UrdfDocument d = read_urdf_document(text, path);
  ChainModel model;
  model.urdf_base = base_name;
  model.urdf_tip = tip_name;
  read_kinegen_element(d.robot, path, model);
  read_urdf_model(d, text, path);
  const tinyxml2::XMLElement* robot_element = d.robot;
  const UrdfLines& lines = d.lines;
  const urdf::ModelInterfaceSharedPtr& urdf_model = d.model;
  const auto joints = chain_joints(*urdf_model, lines, model.urdf_base, model.urdf_tip, path);
  model.name = identifier_of(urdf_model->getName());
  model.description = fmt::format("URDF robot '{}', chain {} -> {}", urdf_model->getName(), model.urdf_base, model.urdf_tip);
  model.source_path = path;
  model.source_text = text;
  model.length_unit = LengthUnit::Metre;
  model.file_angle_unit = AngleUnit::Radian;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const auto& j : joints) {
    const int line = line_in(lines.joint, j->name);
    const Eigen::Isometry3d origin = checked_origin(d, *j, path);
    if (j->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    model.joints.push_back(movable_joint(*j, pending * origin, path, line));
    pending = Eigen::Isometry3d::Identity();
    if (model.dof() > limits::kMaxJoints) {
      throw RobotFileError(path, line, 0, "chain",
                           fmt::format("more than {} movable joints between '{}' and '{}' are not supported", limits::kMaxJoints,
                                       model.urdf_base, model.urdf_tip));
    }
  }
  if (model.joints.empty()) {
    throw RobotFileError(path, 0, 0, "chain",
                         fmt::format("no movable joint between '{}' and '{}'", model.urdf_base, model.urdf_tip));
  }
  model.tool = pending;
  read_joint_terms(robot_element, path, model);
  read_free_joint(robot_element, path, model);
  return model;
}

ChainModel load_urdf_file(const std::string& path, const std::string& base, const std::string& tip) {
  return parse_urdf_text(read_input_file<RobotFileError>(path, limits::kMaxRobotFileBytes, "robot file"), path, base, tip);
}

}  // namespace kinegen
