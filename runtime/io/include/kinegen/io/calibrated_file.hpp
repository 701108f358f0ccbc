// Calibrated robot files: the nominal robot file with the identified error
// parameters in an `errors` section (file units), which every command reads
// back as the calibrated arm (docs/calibration.md).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen {

// For a robot read from a URDF (model.urdf_tip set) the text is a URDF: the
// source file with the errors folded into the origins of the chain's joints
// (E_{k-1} into joint k's origin, through the fixed joints between; E_n into
// the first fixed joint after the last movable one, or a new fixed joint and
// link "<tip>_calibrated" when there is none), and a <kinegen base tip/>
// element naming the chain. URDF tools read it as they read the original.
// `registration` (all 6(n+1) errors, E_0 and E_n set; empty: none) goes into a
// <kinegen_registration mount_a mount_b/> element, as a loop's into its
// <kinegen_loop/>, when `model` is a nominal URDF (not one calibrated before).
std::string calibrated_urdf_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& terms,
                                 const std::string& comment, const Eigen::VectorXd& registration = {});

// For a loop through a URDF tree (model.urdf_loop: load_urdf_loop), the
// source file with the loop's errors folded into the origins of the joints on
// its way and of its two mounts (core/tree_model.hpp: loop_origins); checked
// to read back as the calibrated loop. No joint terms yet. A <kinegen_loop a
// b nominal_hash/> element records the nominal loop it was identified on, and
// `registration` (the loop's errors with its two mounts alone fitted, E_0 and
// E_n; empty: none) as its mount_a and mount_b, for validation against the
// registration on held-out rows (loop_registration).
std::string calibrated_loop_urdf_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& terms,
                                      const std::string& comment, const Eigen::VectorXd& registration = {});
// The registration a calibrated loop URDF stores for its loop (the errors of
// `loop`, a loop chain read from that file: E_0 and E_n set, the rest 0), or
// nothing. Throws RobotFileError for a malformed element.
std::optional<Eigen::VectorXd> loop_registration(const ChainModel& loop);
// The registration a calibrated file stores: a robot YAML's `registration`
// section (all 6(n+1) errors, in the model's units), a loop URDF's
// (loop_registration), a chain URDF's <kinegen_registration/>, or nothing. Throws RobotFileError for a malformed one.
std::optional<Eigen::VectorXd> registration_of(const ChainModel& model);

// The loop of `nominal` (a loop chain) read from a calibrated URDF for
// validation: `path` must name a URDF of the whole tree (else
// std::invalid_argument "NAME: ..."; `name` is how the caller calls it).
ChainModel load_calibrated_loop(const std::string& path, const ChainModel& nominal, const std::string& name = "--calibration");

// A point on a link of a tree identified with it (calibrate --tree-points: a
// marker, a reflector), in the link's frame, metres.
struct LinkPoint {
  std::string name, link;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
};
// The tree's URDF with several chains' errors (calibrate_chains: one base
// link, a frame the chains share has the same errors in each) folded into the
// origins of the joints on their ways (loop_origins). Each chain's last frame
// E_n is folded only with `fold_ends` (a tool's point held at fixed points);
// else it is the chain's point on its link, written with `points` as
// <kinegen_point name link xyz/> elements (which URDF tools ignore). Checked
// to read back as every calibrated chain; throws std::invalid_argument.
// With `sensor_frame` (the instrument's frame the points were measured in,
// world_from_sensor), also a <kinegen_sensor_frame base xyz rpy/> element;
// with `registration` (the registration baseline: each point on its link
// fitted alone with the nominal joints on the same rows, validate's
// registration row), <kinegen_registration_point name link xyz/> elements.
std::string calibrated_tree_urdf_text(const TreeModel& tree, const std::vector<TreeChain>& chains,
                                      const std::vector<Eigen::VectorXd>& errors, bool fold_ends,
                                      const std::vector<LinkPoint>& points, const std::string& comment,
                                      const std::optional<Eigen::Isometry3d>& sensor_frame = std::nullopt,
                                      const std::vector<LinkPoint>& registration = {});
// The instrument's frame a calibrated tree's URDF stores for chains from `base`, or none;
// throws RobotFileError for a malformed element.
std::optional<Eigen::Isometry3d> stored_sensor_frame(const TreeModel& calibrated, const std::string& base);
// The tree's URDF with new origins for some joints (tree joint, origin: a
// simulated true tree) and `points` as <kinegen_point/> elements, every other
// line as it was; checked to read back so. Throws std::invalid_argument.
std::string tree_urdf_text(const TreeModel& tree, const std::vector<std::pair<int, Eigen::Isometry3d>>& origins,
                           const std::vector<LinkPoint>& points, const std::string& comment);
// The <kinegen_point/> elements of a calibrated tree's URDF; throws RobotFileError for a malformed one.
std::vector<LinkPoint> link_points(const TreeModel& calibrated);
// Its <kinegen_registration_point/> elements (none in a file written without them), read the same way.
std::vector<LinkPoint> registration_link_points(const TreeModel& calibrated);

// Text of a calibrated robot file: the nominal file with an `errors` section
// (file units), replacing one written before.
std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment);
// The same with non-geometric joint terms: a `joint_terms` section in YAML, a
// <kinegen_joint_terms> element (which URDF tools ignore) in a URDF. The terms
// add to the model's own, as the errors do (terms identified through a robot
// that already applies them are increments; the sum is exact to first order).
// A robot YAML also gets `registration` when given (the errors of the base and
// tool fitted alone on the same training data, composed with the model's own
// errors as `errors` are: registration_of); a URDF as calibrated_urdf_text says.
std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& terms,
                                  const std::string& comment, const Eigen::VectorXd& registration = {});

}  // namespace kinegen
