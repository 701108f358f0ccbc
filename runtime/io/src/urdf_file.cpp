#include "kinegen/io/urdf_file.hpp"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

namespace kinegen {

namespace {

// Line of the first element <tag name="name"> in the document (0 if not found).
int line_of(const tinyxml2::XMLDocument& doc, const char* tag, const std::string& name) {
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return 0;
  for (const auto* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
    const char* n = e->Attribute("name");
    if (n && name == n) return e->GetLineNum();
  }
  return 0;
}

Eigen::Isometry3d pose_of(const urdf::Pose& p) {
  double roll = 0, pitch = 0, yaw = 0;
  p.rotation.getRPY(roll, pitch, yaw);
  // Through xyz_rpy (exact sines and cosines) so that quarter turns give exact
  // 0 and +-1 and the generated code folds them away.
  return xyz_rpy({p.position.x, p.position.y, p.position.z}, {roll, pitch, yaw});
}

}  // namespace

ChainModel parse_urdf_text(const std::string& text, const std::string& path, const std::string& base_name,
                           const std::string& tip_name) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw RobotFileError(path, doc.ErrorLineNum(), 0, "", fmt::format("malformed XML: {}", doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* robot_element = doc.FirstChildElement("robot");
  if (!robot_element) throw RobotFileError(path, 1, 0, "robot", "not a URDF: no <robot> element");
  std::string base = base_name, tip = tip_name;
  std::vector<IkPreference> prefer;
  if (const auto* k = robot_element->FirstChildElement("kinegen")) {
    if (base.empty() && k->Attribute("base")) base = k->Attribute("base");
    if (tip.empty() && k->Attribute("tip")) tip = k->Attribute("tip");
    std::stringstream words(k->Attribute("prefer") ? k->Attribute("prefer") : "");
    for (std::string word; words >> word;) {
      const std::optional<IkPreference> p = parse_ik_preference(word);
      if (!p) {
        throw RobotFileError(path, k->GetLineNum(), 0, "kinegen.prefer",
                             "unknown IK preference '" + word + "' (allowed: " + kIkPreferenceWords + ")");
      }
      prefer.push_back(*p);
    }
  }
  if (base.empty() || tip.empty()) {
    throw RobotFileError(path, robot_element->GetLineNum(), 0, "kinegen",
                         "name the chain: --base LINK --tip LINK (or a <kinegen base=\"...\" tip=\"...\"/> element)");
  }
  // Checks urdfdom does not make, with the element's line.
  for (const auto* j = robot_element->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
    if (j->FirstChildElement("mimic")) {
      throw RobotFileError(path, j->GetLineNum(), 0, fmt::format("joint '{}'", name),
                           "mimic joints are not supported (the chain must have independent joints)");
    }
  }
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(text);
  if (!urdf_model) {
    throw RobotFileError(path, 0, 0, "robot", "urdfdom rejected the file (its message is above: a missing attribute, "
                                              "an unknown joint type, a link referenced but not defined, ...)");
  }
  const auto tip_link = urdf_model->getLink(tip);
  if (!tip_link) throw RobotFileError(path, 0, 0, "--tip", fmt::format("no link named '{}' in the file", tip));
  if (!urdf_model->getLink(base)) throw RobotFileError(path, 0, 0, "--base", fmt::format("no link named '{}' in the file", base));
  // Walk up from the tip to the base.
  std::vector<urdf::JointConstSharedPtr> path_joints;
  for (urdf::LinkConstSharedPtr link = tip_link; link->name != base;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      throw RobotFileError(path, line_of(doc, "link", tip), 0, fmt::format("link '{}'", tip),
                           fmt::format("is not below link '{}': the chain from the tip reaches the root '{}' without "
                                       "meeting the base",
                                       base, link->name));
    }
    path_joints.push_back(joint);
    link = urdf_model->getLink(joint->parent_link_name);
  }
  std::reverse(path_joints.begin(), path_joints.end());
  ChainModel model;
  model.name = urdf_model->getName();
  for (char& c : model.name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  if (model.name.empty() || std::isdigit(static_cast<unsigned char>(model.name[0]))) model.name = "urdf_" + model.name;
  std::transform(model.name.begin(), model.name.end(), model.name.begin(), [](unsigned char c) { return std::tolower(c); });
  model.description = fmt::format("URDF robot '{}', chain {} -> {}", urdf_model->getName(), base, tip);
  model.source_path = path;
  model.source_text = text;
  model.ik_preferences = prefer;
  model.urdf_base = base;
  model.urdf_tip = tip;
  model.length_unit = LengthUnit::Metre;
  model.file_angle_unit = AngleUnit::Radian;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const auto& j : path_joints) {
    const int line = line_of(doc, "joint", j->name);
    const std::string key = fmt::format("joint '{}'", j->name);
    const Eigen::Isometry3d origin = pose_of(j->parent_to_joint_origin_transform);
    switch (j->type) {
      case urdf::Joint::FIXED:
        pending = pending * origin;
        continue;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        throw RobotFileError(path, line, 0, key,
                             fmt::format("{} joints are not supported in a serial chain (revolute, continuous, prismatic "
                                         "or fixed only)",
                                         j->type == urdf::Joint::FLOATING ? "floating" : "planar"));
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
      default:
        break;
    }
    if (j->mimic) throw RobotFileError(path, line, 0, key, "mimic joints are not supported");
    Joint joint;
    joint.name = j->name;
    joint.type = j->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    joint.before = pending * origin;
    pending = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-12) throw RobotFileError(path, line, 0, key + ".axis", "the axis is zero");
    joint.axis = axis.normalized();
    if (j->type == urdf::Joint::CONTINUOUS) {
      joint.lower = -M_PI;
      joint.upper = M_PI;
    } else {
      if (!j->limits) throw RobotFileError(path, line, 0, key + ".limit", "missing (required for revolute and prismatic joints)");
      joint.lower = j->limits->lower;
      joint.upper = j->limits->upper;
      if (!(joint.lower < joint.upper)) {
        throw RobotFileError(path, line, 0, key + ".limit",
                             fmt::format("lower {} is not below upper {}", joint.lower, joint.upper));
      }
    }
    joint.source_line = line;
    model.joints.push_back(joint);
  }
  if (model.joints.empty()) {
    throw RobotFileError(path, 0, 0, "chain", fmt::format("no movable joint between '{}' and '{}'", base, tip));
  }
  model.tool = pending;
  return model;
}

ChainModel load_urdf_file(const std::string& path, const std::string& base, const std::string& tip) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotFileError(path, 0, 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_urdf_text(text.str(), path, base, tip);
}

std::string urdf_text(const ChainModel& model) {
  const double to_metres = model.length_unit == LengthUnit::Millimetre ? 1e-3 : 1.0;
  auto origin = [&](const Eigen::Isometry3d& t) {
    const Eigen::Vector3d p = t.translation() * to_metres;
    const Eigen::Vector3d rpy = rpy_of(t.linear());
    const double roll = rpy.x(), pitch = rpy.y(), yaw = rpy.z();
    return fmt::format("<origin xyz=\"{:.17g} {:.17g} {:.17g}\" rpy=\"{:.17g} {:.17g} {:.17g}\"/>", p.x(), p.y(), p.z(), roll,
                       pitch, yaw);
  };
  std::string prefer;
  for (IkPreference p : model.ik_preferences) prefer += (prefer.empty() ? "" : " ") + std::string(to_string(p));
  if (!prefer.empty()) prefer = " prefer=\"" + prefer + "\"";
  std::string out = fmt::format("<?xml version=\"1.0\"?>\n<!-- Written by kinegen from {} ({}). Lengths in metres. -->\n"
                                "<robot name=\"{}\">\n  <kinegen base=\"world\" tip=\"tool\"{}/>\n  <link name=\"world\"/>\n",
                                model.source_path, model.description, model.name, prefer);
  for (int i = 0; i <= model.dof(); ++i) out += fmt::format("  <link name=\"link{}\"/>\n", i);
  out += "  <link name=\"tool\"/>\n";
  out += fmt::format("  <joint name=\"base_mount\" type=\"fixed\"><parent link=\"world\"/><child link=\"link0\"/>{}</joint>\n",
                     origin(model.base));
  Eigen::Isometry3d carry = Eigen::Isometry3d::Identity();  // the previous joint's `after`
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    // URDF joints have no offset: a revolute offset becomes a rotation in the
    // origin only when the axis is the frame's own; otherwise it is folded by
    // rotating the origin about the axis (same motion, q measured the same way).
    Eigen::Isometry3d before = carry * j.before;
    if (j.offset != 0) {
      Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
      if (j.type == JointType::Revolute) {
        shift.linear() = Eigen::AngleAxisd(j.offset, j.axis).toRotationMatrix();
      } else {
        shift.translation() = j.offset * j.axis;
      }
      before = before * shift;
    }
    const bool prismatic = j.type == JointType::Prismatic;
    const double scale = prismatic ? to_metres : 1.0;
    out += fmt::format("  <joint name=\"{}\" type=\"{}\"><parent link=\"link{}\"/><child link=\"link{}\"/>{}"
                       "<axis xyz=\"{:.17g} {:.17g} {:.17g}\"/><limit lower=\"{:.17g}\" upper=\"{:.17g}\" effort=\"0\" "
                       "velocity=\"0\"/></joint>\n",
                       j.name, prismatic ? "prismatic" : "revolute", i, i + 1, origin(before), j.axis.x(), j.axis.y(),
                       j.axis.z(), j.lower * scale, j.upper * scale);
    carry = j.after;
  }
  out += fmt::format("  <joint name=\"tool_mount\" type=\"fixed\"><parent link=\"link{}\"/><child link=\"tool\"/>{}</joint>\n",
                     model.dof(), origin(carry * model.tool));
  out += "</robot>\n";
  return out;
}

}  // namespace kinegen
