// The URDF front end (urdfdom): the chain from a base link to a tip link as a
// ChainModel (lengths in metres, angles in radians), and the URDF of any
// chain model (for viewing a DH robot in common robotics tools).
#pragma once

#include <string>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen {

// Reads the chain base -> tip of a URDF. `base` and `tip` empty: taken from the
// file's <kinegen base="..." tip="..."/> element (written by urdf_text; URDF
// tools ignore it). Revolute, continuous (limits -pi..pi) and prismatic joints
// with any axis; fixed joints are folded into the neighbouring transforms.
// Throws RobotFileError naming the element for malformed XML, a missing link
// (key "base" or "tip": the arguments, which the CLI calls --base and --tip),
// a tip not below the base, mimic, floating and planar joints, a zero axis or
// inverted limits.
ChainModel parse_urdf_text(const std::string& text, const std::string& path, const std::string& base = "",
                           const std::string& tip = "");
ChainModel load_urdf_file(const std::string& path, const std::string& base = "", const std::string& tip = "");

// The whole URDF as a tree (every link and joint; floating, planar and mimic
// joints kept as TreeJointKind::Unsupported, refused only on a chain's way),
// for robots with several branches: tree_chain (core/tree_model.hpp) then
// gives the chain or loop between any two links. The same checks as
// parse_urdf_text; throws RobotFileError.
TreeModel parse_urdf_tree(const std::string& text, const std::string& path);
TreeModel load_urdf_tree(const std::string& path);

// The loop a -> b of a URDF tree (tree_chain's chain: link b in link a's
// frame, through their common ancestor). Throws RobotFileError.
ChainModel load_urdf_loop(const std::string& path, const std::string& a, const std::string& b);
// Same, from text already in memory; `path` names it in messages.
ChainModel parse_urdf_loop(const std::string& text, const std::string& path, const std::string& a, const std::string& b);

// A URDF of the chain (links link0..linkN and "tool", joint origins with
// xyz/rpy, axes and limits in metres and radians) with the <kinegen> element
// naming the chain, so that parse_urdf_text(urdf_text(m)) has m's kinematics:
// names escaped, the comment free of "--", the fixed joints named apart from
// the chain's, and the text read back before it is returned (std::logic_error
// if it did not read as m; std::invalid_argument for two joints of one name).
std::string urdf_text(const ChainModel& model);

}  // namespace kinegen
