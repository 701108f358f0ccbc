// Robot files into a ChainModel: the YAML robot description (docs/robot-format.md,
// calibrated files included), UR's default_kinematics.yaml, and through
// load_chain the URDF front end (urdf_file.hpp) as well.
#pragma once

#include <string>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/file_error.hpp"

namespace kinegen {

// Reads and validates a robot file: YAML (a DH table), or a URDF (*.urdf,
// urdf_file.hpp) that names its chain in a <kinegen> element. Throws RobotFileError.
ChainModel load_robot_file(const std::string& path);
// Whether `name` is a robot file's name: a lower-case identifier [a-z][a-z0-9_]*.
bool is_robot_name(const std::string& name);
// Whether a path names a URDF (it ends in ".urdf", in any case): such a file is read as one.
bool is_urdf_path(const std::string& path);
// The one chain loader, where the file's format is told: the chain base -> tip
// of a URDF (base and tip empty: the file's <kinegen> element), otherwise a
// robot file (load_robot_file: a DH table, a calibrated file, UR's
// default_kinematics.yaml). `base` or `tip` for a file that is not a URDF:
// RobotFileError naming the file. With `loop`, the loop base -> tip of a URDF
// tree instead (through the links' common ancestor: load_urdf_loop).
ChainModel load_chain(const std::string& path, const std::string& base = "", const std::string& tip = "", bool loop = false);
// Same, from text already in memory; `path` names it in messages.
ChainModel parse_robot_text(const std::string& text, const std::string& path);
// Same, along a chain as load_chain names it (a generated header's kBaseLink,
// kTipLink and kLoop read its embedded source along the chain it was generated for).
ChainModel parse_robot_text(const std::string& text, const std::string& path, const std::string& base, const std::string& tip,
                            bool loop);
// The model generated robot G (a generated header's struct) was generated
// from: the source it embeds, along its chain (the file's, or its loop).
template <class G>
ChainModel generated_model() {
  const std::string base(G::kLoop ? G::kBaseLink : ""), tip(G::kLoop ? G::kTipLink : "");
  return parse_robot_text(std::string(G::kSourceText), std::string(G::kSourceFile), base, tip, G::kLoop);
}

}  // namespace kinegen
