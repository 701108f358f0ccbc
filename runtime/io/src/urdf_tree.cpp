#include <fmt/format.h>
#include <tinyxml2.h>

#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "urdf_chain.hpp"

namespace kinegen {

namespace {

TreeJoint tree_joint(const UrdfDocument& d, const urdf::Joint& j, const TreeModel& tree, const std::string& path) {
  TreeJoint t;
  t.name = j.name;
  t.source_line = joint_line(d, j.name);
  t.parent = tree.link(j.parent_link_name);
  t.child = tree.link(j.child_link_name);
  t.origin = checked_origin(d, j, path);
  if (j.type == urdf::Joint::FIXED) return t;
  if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR || j.type == urdf::Joint::UNKNOWN) {
    t.kind = TreeJointKind::Unsupported;
    t.unsupported = j.type == urdf::Joint::FLOATING ? "floating"
                    : j.type == urdf::Joint::PLANAR ? "planar"
                                                    : "of an unknown type";
    return t;
  }
  const Joint chain = movable_joint(j, t.origin, path, t.source_line);  // the axis and limits checked as in a chain
  t.kind = chain.type == JointType::Prismatic ? TreeJointKind::Prismatic : TreeJointKind::Revolute;
  t.axis = chain.axis;
  t.lower = chain.lower;
  t.upper = chain.upper;
  if (j.mimic) {
    t.kind = TreeJointKind::Unsupported;
    t.unsupported = fmt::format("a mimic joint (it mimics '{}')", j.mimic->joint_name);
  }
  return t;
}

}  // namespace

TreeModel parse_urdf_tree(const std::string& text, const std::string& path) {
  UrdfDocument d = read_urdf_document(text, path);
  read_urdf_model(d, text, path);
  TreeModel tree;
  tree.robot_name = d.model->getName();
  tree.name = identifier_of(tree.robot_name);
  tree.source_path = path;
  tree.source_text = text;
  tree.length_unit = LengthUnit::Metre;
  std::vector<urdf::LinkSharedPtr> links;
  d.model->getLinks(links);
  for (const auto& l : links) tree.links.push_back({l->name, -1, link_line(d, l->name)});
  // Joints in file order (their lines), so that messages and outputs follow the file.
  std::vector<urdf::JointSharedPtr> joints;
  for (const auto& [name, j] : d.model->joints_) joints.push_back(j);
  std::sort(joints.begin(), joints.end(),
            [&](const auto& x, const auto& y) { return joint_line(d, x->name) < joint_line(d, y->name); });
  for (const auto& j : joints) {
    tree.joints.push_back(tree_joint(d, *j, tree, path));
    tree.links[tree.joints.back().child].parent_joint = static_cast<int>(tree.joints.size()) - 1;
  }
  if (tree.root() < 0) throw RobotFileError(path, 0, 0, "robot", "no root link");
  return tree;
}

TreeModel load_urdf_tree(const std::string& path) {
  return parse_urdf_tree(read_input_file<RobotFileError>(path, limits::kMaxRobotFileBytes, "robot file"), path);
}

ChainModel load_urdf_loop(const std::string& path, const std::string& a, const std::string& b) {
  return parse_urdf_loop(read_input_file<RobotFileError>(path, limits::kMaxRobotFileBytes, "robot file"), path, a, b);
}

ChainModel parse_urdf_loop(const std::string& text, const std::string& path, const std::string& a, const std::string& b) {
  ChainModel loop = tree_chain(parse_urdf_tree(text, path), a, b).chain;
  // A calibrated loop's <kinegen_loop a b nominal_hash/>: the nominal loop it was identified on.
  tinyxml2::XMLDocument doc;
  doc.Parse(loop.source_text.c_str(), loop.source_text.size());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const auto* e = robot ? robot->FirstChildElement("kinegen_loop") : nullptr; e; e = e->NextSiblingElement("kinegen_loop")) {
    if (!e->Attribute("a", a.c_str()) || !e->Attribute("b", b.c_str())) continue;
    const std::string hash = e->Attribute("nominal_hash") ? e->Attribute("nominal_hash") : "";
    if (hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos) {
      throw RobotFileError(path, e->GetLineNum(), 0, "kinegen_loop.nominal_hash",
                           "expected 16 hex digits (written by kinegen calibrate --loop)");
    }
    loop.nominal_hash = hash;
  }
  return loop;
}

}  // namespace kinegen
