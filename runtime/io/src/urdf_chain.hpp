// The URDF reader's pieces (urdf_file.cpp), shared by the chain reader, the
// tree reader (urdf_tree.cpp) and the reader of the chain's visuals (urdf_visuals.cpp).
#pragma once

#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <memory>

#include <map>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// Lines of the <link> and <joint> elements by name (for messages; empty maps give line 0).
struct UrdfLines {
  std::map<std::string, int> link, joint;
};

// urdf::parseURDF with urdfdom's console output (console_bridge) collected
// instead of printed: a URDF with undefined materials would print a warning
// for each, at every command. `errors` gets the error messages (for the
// refusal of a file urdfdom rejects); warnings concern what kinegen does not
// read (materials, visuals) and are dropped.
urdf::ModelInterfaceSharedPtr parse_urdf_quietly(const std::string& text, std::string* errors = nullptr);

// The joints from `base` to `tip`, in order. Throws RobotFileError for a missing
// link, a tip not below the base, and a mimic joint in the chain.
std::vector<urdf::JointConstSharedPtr> chain_joints(const urdf::ModelInterface& urdf_model, const UrdfLines& lines,
                                                    const std::string& base, const std::string& tip, const std::string& path);

// A URDF read and checked: the XML (with its lines), then urdfdom's model.
struct UrdfDocument {
  std::unique_ptr<tinyxml2::XMLDocument> xml;
  const tinyxml2::XMLElement* robot = nullptr;
  UrdfLines lines;
  urdf::ModelInterfaceSharedPtr model;
};
// The checks of the text (size, UTF-8, entities, tags) and the XML parse. Throws RobotFileError.
UrdfDocument read_urdf_document(const std::string& text, const std::string& path);
// The structure checks (element lines, one parent per link, no cycle) and urdfdom's parse, into d.
void read_urdf_model(UrdfDocument& d, const std::string& text, const std::string& path);
// A joint's origin from the XML's own numbers, checked against urdfdom's.
Eigen::Isometry3d checked_origin(const UrdfDocument& d, const urdf::Joint& j, const std::string& path);
int joint_line(const UrdfDocument& d, const std::string& name);  // 0 when unknown
int link_line(const UrdfDocument& d, const std::string& name);
// One movable URDF joint (revolute, continuous, prismatic) as a chain joint
// with `origin` as its `before`: its axis and limits checked. Throws
// RobotFileError for floating and planar joints, a zero axis, bad limits.
Joint movable_joint(const urdf::Joint& j, const Eigen::Isometry3d& origin, const std::string& path, int line);

}  // namespace kinegen
