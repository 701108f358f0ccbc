// The chain of a URDF between two links (urdf_file.cpp), shared by the URDF
// reader and the reader of the chain's visuals (urdf_visuals.cpp).
#pragma once

#include <urdf_model/model.h>

#include <map>
#include <string>
#include <vector>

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
                                                    const std::string& base, const std::string& tip,
                                                    const std::string& path);

}  // namespace kinegen
