// The one kinematic model every part of kinegen reads: a serial chain of
// fixed transforms and joint motions. DH and modified-DH tables, URDF chains and
// UR calibration files are front ends that build it (io's load_chain); the generator and the numeric reference both
// consume it, so a check between them compares two derivations of one model.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kinegen/codegen/types.hpp"
#include "kinegen/core/eigen_abi.hpp"

namespace kinegen {

const char* to_string(JointType type);
const char* to_string(LengthUnit unit);   // "mm" or "m"
double metres_per_unit(LengthUnit unit);  // 1e-3 or 1
const char* to_string(AngleUnit unit);    // "deg" or "rad"
const char* to_string(DhConvention convention);

// Sine and cosine of an angle in radians; exact 0 and +-1 when the angle is a
// multiple of 90 degrees (within 1e-12 rad), so that generated code can fold
// them away and the numeric reference sees the same constants.
struct SinCos {
  double s;
  double c;
  bool quadrantal;  // true when the angle is k * pi/2
  int quadrant;     // k mod 4 when quadrantal
};
SinCos exact_sincos(double angle_rad);

// Rigid transforms built with exact_sincos.
Eigen::Isometry3d rot_x(double angle_rad);
Eigen::Isometry3d rot_y(double angle_rad);
Eigen::Isometry3d rot_z(double angle_rad);
Eigen::Isometry3d translation(double x, double y, double z);
// URDF convention: fixed axes, roll about x, then pitch about y, then yaw about z,
// i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
// Its inverse: (roll, pitch, yaw) of a rotation, pitch in [-pi/2, pi/2]
// (roll = 0 at the gimbal-lock pitches).
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& rotation);

// One DH row as written in the file, converted to radians and the file's length unit.
struct DhRow {
  double a = 0, d = 0, alpha = 0, theta = 0;
};

// One joint of the chain. Link i's transform is
//   before * motion(q_i + offset) * after,
// where motion is a rotation about `axis` (revolute) or a translation along it
// (prismatic), with `axis` a unit vector in the frame reached after `before`.
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double offset = 0;  // rad or length unit
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
  double lower = 0, upper = 0;  // limits on q (not on q + offset)
  int source_line = 0;          // 1-based line in the robot file, 0 if unknown
};

// How to choose among inverse-kinematics solutions, declared in the robot file
// (docs/robot-format.md) and applied in order by kinegen::choose_solution,
// after "within the joint limits" and before "nearest to the current
// configuration". The elbow rules compare the elbow (frame 2's origin) with the
// line from the shoulder (frame 1) to the wrist centre (frame 4), along world z;
// the wrist rules the sign of joint 5.
enum class IkPreference { ElbowUp, ElbowDown, WristNoFlip, WristFlip };
const char* to_string(IkPreference preference);                                  // "elbow_up", ...
std::optional<IkPreference> ik_preference_from_string(const std::string& word);  // nothing for another word
inline constexpr const char* kIkPreferenceWords = "elbow_up, elbow_down, wrist_noflip, wrist_flip";

// Non-geometric joint errors, identified by `kinegen calibrate --terms`: the
// joint's effective value is q_i + compliance_i tau_i(q) + sine_i sin(q_i) +
// cosine_i cos(q_i), tau_i the gravity torque shape of a lumped-mass model
// (kinematics/joint_terms.hpp). Each vector has one entry per joint, or none.
struct JointTerms {
  Eigen::VectorXd compliance, sine, cosine;
  // The nominal chain the lever arms of tau are taken on (kinematics'
  // joint_term_geometry), where the file records it: a calibrated URDF folds
  // its errors into the joint origins, so it keeps the nominal ones in
  // <kinegen_joint_terms> (each joint's `before`, then the tool: n + 1).
  // Empty: the chain's own geometry with its `errors` taken out.
  std::vector<Eigen::Isometry3d> lever;
  int source_line = 0;  // where a robot file gives them (0: not from a file)
  bool empty() const { return compliance.size() == 0 && sine.size() == 0 && cosine.size() == 0; }
};

struct ChainModel {
  std::string name;
  std::string description;
  std::string source_path;  // as given to the parser
  std::string source_text;  // the file's exact content
  LengthUnit length_unit = LengthUnit::Metre;
  AngleUnit file_angle_unit = AngleUnit::Radian;  // angles inside the model are radians
  std::optional<DhConvention> convention;         // set when built from a DH table
  std::vector<DhRow> dh;                          // the table, when built from one
  // world (mounting) frame -> frame 0; frame n -> tool frame
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  std::vector<Joint> joints;
  // Identified error parameters (error_model.hpp), 6(n+1) of them, from a
  // calibrated robot file's `errors` section; empty for a nominal robot. They
  // are already folded into the chain: base <- base E_0, joint i's after <-
  // after E_i, so everything that reads the chain sees the calibrated arm.
  Eigen::VectorXd errors;
  JointTerms joint_terms;                    // from a calibrated robot file's `joint_terms` section; empty otherwise
  std::vector<IkPreference> ik_preferences;  // in order of importance
  int ik_free_joint = -1;  // 0-based: the joint a 7-joint arm's closed-form IK holds (robot file ik.free_joint), -1: chosen
  std::string urdf_base, urdf_tip;  // the chain's links, when read from a URDF
  bool urdf_loop = false;  // read as the loop urdf_base -> urdf_tip through a URDF tree (tree_model.hpp), not down from the base
  // geometry_hash of the nominal chain a calibrated file was identified on:
  // stored in a calibrated file, else (robot YAML) computed before its errors
  // are folded in. Empty when unknown: a URDF without kinegen's
  // <kinegen nominal_hash>, a model built in code.
  std::string nominal_hash;

  int dof() const { return static_cast<int>(joints.size()); }
  // A length that scales the arm: the sum of every fixed offset plus the
  // largest prismatic travel. Absolute tolerances are taken relative to it.
  double reach() const;
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
};

// The exact error transform of one frame (six parameters x, y, z, p, r, s).
Eigen::Isometry3d error_isometry(const double* e);
// Inverse of error_isometry: the six parameters of a rigid transform.
Eigen::Matrix<double, 6, 1> error_parameters(const Eigen::Isometry3d& t);
// Folds error parameters into the chain (base and each joint's `after`),
// composing with errors already folded in, and records the total in `errors`.
void apply_errors(ChainModel& model, const Eigen::VectorXd& eps);
// The nominal chain of a calibrated model: its errors taken out of the frames
// again (base <- base E_0^-1, after_i <- after_i E_i^-1) and `errors` emptied;
// the model itself when it has none. Closed-form IK finds the structure of a
// calibrated arm on it (a calibration breaks the exact structure).
ChainModel without_errors(const ChainModel& model);

// The error parameters that turn chain `from` into chain `to` exactly, when
// both have the same joints (types, axes, offsets) and differ only in their
// fixed transforms: apply_errors(from, result) places the tool as `to` does for
// every joint value (a calibrated URDF read back, a simulated true arm).
// Throws std::invalid_argument naming the first joint that differs otherwise.
Eigen::VectorXd errors_between(const ChainModel& from, const ChainModel& to);

// A configuration drawn uniformly inside the joint limits.
Eigen::VectorXd random_configuration(const ChainModel& model, std::mt19937_64& rng);

// A name as an identifier for generated code: letters and digits lower-cased,
// anything else '_', "urdf_" in front of an empty name or a leading digit.
std::string identifier_of(std::string name);

// 64-bit FNV-1a of a text, as 16 hex digits: identifies the exact source a
// generated file came from (not a cryptographic hash).
std::string content_hash(const std::string& text);

// content_hash of everything that places the tool for given joint values: the
// name, length unit, base, tool, and each joint's name, type, axis, offset and
// fixed transforms (not limits, IK preferences or joint terms).
std::string geometry_hash(const ChainModel& model);
// model.nominal_hash, or the model's own geometry_hash when it has none.
std::string nominal_hash_of(const ChainModel& model);
// Empty when `calibrated` (a calibrated or true arm read from a file) was
// identified on `nominal`; otherwise what differs, e.g. "joint 6 is prismatic,
// not revolute". Without a nominal_hash in `calibrated` only the name, units,
// joints and DH rows are compared.
std::string nominal_mismatch(const ChainModel& nominal, const ChainModel& calibrated);

}  // namespace kinegen
