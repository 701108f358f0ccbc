// UR's calibration file (ur_description's default_kinematics.yaml, what
// ur_calibration writes and the ROS drivers read as kinematics_config /
// kinematics_params): the joint origins of a 6R arm from base_link to tool0.
// Reading it is part of the robot-file parser (robot_file.hpp); this writes one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// Whether `hash` has the form of UR's calibration checksum, calib_<digits>.
bool is_ur_hash(const std::string& hash);

// Which of ur_description's frames the arm's world frame is. UR's file holds
// the origins from base_link_inertia, the controller's own base frame (the
// pendant's "Base", ur_description's `base` link); ROS's base_link (REP 103, x
// forward) is that frame turned by pi about z.
enum class UrWorldFrame {
  Base,      // the controller's base: a DH table from UR's published parameters
  BaseLink,  // ROS's base_link: a URDF of ur_description, or a UR calibration file as kinegen reads it
};
const char* to_string(UrWorldFrame frame);  // "base", "base_link"
std::optional<UrWorldFrame> ur_world_frame_from_string(const std::string& word);
// The frame a robot file's world is taken to be: Base for a DH table, BaseLink
// for a URDF or a UR calibration file (whose reader puts base_link first).
UrWorldFrame default_ur_world_frame(const ChainModel& model);

struct UrKinematicsOptions {
  // kinematics.hash: UR's calibration checksum (ur_calibration reads it from
  // the controller). Empty: the source file's own when it was a UR file, else
  // calib_<kinegen's geometry hash as a decimal number>.
  std::string hash;
  // The format holds the tip only on joint 6's axis with its z along it (tool0
  // is wrist_3_link). A robot file whose tip is off that axis or tilted is
  // refused unless dropped; `notes` then says what was left out.
  bool drop_tool = false;
  // The arm's world frame; nullopt: default_ur_world_frame. The file says which.
  std::optional<UrWorldFrame> world;
};

// The file for `model` with the calibration `errors` (6(n+1), error_model.hpp;
// empty: none), or nullopt with the reason in `why_not`, in ur_calibration's
// form: each joint's origin from base_link_inertia on, the shift along a
// joint's axis in its own origin (shoulder z is d1, where ur_description's
// meshes expect each link's frame). E_0 ... E_5 go into the joint origins. E_6, after the last joint, is the tool's offset from tool0 (a
// tracker target, a pointer): the format has no place for it, so it is left
// out and said in `notes`. The model's own tip is tool0. Checked by reading
// the text back: its forward kinematics equal fk_errors(q, errors without E_6)
// (less a dropped tool part) to 1e-9 of the reach.
std::optional<std::string> ur_kinematics_text(const ChainModel& model, const Eigen::VectorXd& errors,
                                              const UrKinematicsOptions& options, std::string* why_not,
                                              std::vector<std::string>* notes = nullptr);

}  // namespace kinegen
