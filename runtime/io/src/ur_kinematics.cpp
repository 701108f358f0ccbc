#include "kinegen/io/ur_kinematics.hpp"

#include <algorithm>
#include <random>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

const char* kNames[] = {"shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"};

// ROS's base_link is the controller's base turned by pi about z (ur_description's base_link-base_link_inertia).
Eigen::Isometry3d base_link_to_base() { return xyz_rpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, M_PI)); }

// A rotation taking z onto the joint axis (identity when it is z already).
Eigen::Isometry3d onto_axis(const Eigen::Vector3d& axis) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  return R;
}

std::string source_hash(const ChainModel& model) {
  try {
    const YAML::Node root = YAML::Load(model.source_text);
    if (root.IsMap() && root["kinematics"] && root["kinematics"]["hash"]) return root["kinematics"]["hash"].Scalar();
  } catch (const YAML::Exception&) {
  }
  return {};
}

// The origins O_1..O_6 with T(q) = W O_1 Rz(q1) ... O_6 Rz(q6) rest (W: the
// world frame to base_link_inertia): each joint's motion written as
// R_i Rz(q) R_i^T and its offset folded in; a shift along joint i's axis that
// follows it commutes with it and goes into O_i (ur_calibration's form).
std::vector<Eigen::Isometry3d> origins(const ChainModel& model, UrWorldFrame world, Eigen::Isometry3d& rest) {
  std::vector<Eigen::Isometry3d> O;
  Eigen::Isometry3d carry =
      (world == UrWorldFrame::BaseLink ? base_link_to_base().inverse() : Eigen::Isometry3d::Identity()) * model.base;
  for (const Joint& j : model.joints) {
    if (!O.empty()) {
      const double along = carry.translation().z();
      O.back() = O.back() * Eigen::Translation3d(0, 0, along);
      carry = Eigen::Translation3d(0, 0, -along) * carry;
    }
    const Eigen::Isometry3d R = onto_axis(j.axis);
    O.push_back(carry * j.before * R);
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.linear() = Eigen::AngleAxisd(j.offset, j.axis.normalized()).toRotationMatrix();
    carry = R.inverse() * offset * j.after;
  }
  rest = carry * model.tool;
  return O;
}

std::string number(double v) { return fmt::format("{}", std::abs(v) < 1e-15 ? 0.0 : v); }

std::string text_of(const ChainModel& model, UrWorldFrame world, const std::vector<Eigen::Isometry3d>& O, const std::string& hash) {
  const double to_m = metres_per_unit(model.length_unit);
  std::string source = model.source_path;
  std::replace_if(
      source.begin(), source.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  std::string s = fmt::format(
      "# UR calibration file of {} (kinegen export --format ur{}{}).\n"
      "# ur_description's kinematics parameters: each joint's origin from the previous link (x, y, z in m;\n"
      "# roll, pitch, yaw in rad about fixed x, y, z), every joint about its z, from base_link_inertia (the\n"
      "# controller's base frame; ROS's base_link is it turned by pi about z) to wrist_3_link (tool0).\n"
      "# The arm's world frame was taken as {} (--ur-frame).\n"
      "# The ROS drivers read it as kinematics_config (ROS 1) or kinematics_params (ROS 2).\n"
      "kinematics:\n",
      model.name, source.empty() ? "" : ", from ", source,
      world == UrWorldFrame::Base ? "the controller's base (base: a DH table, as UR publishes its parameters)"
                                  : "ROS's base_link (base_link: a URDF or UR calibration file)");
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d t = O[i].translation() * to_m, rpy = rpy_of(O[i].linear());
    s += fmt::format("  {}:\n    x: {}\n    y: {}\n    z: {}\n    roll: {}\n    pitch: {}\n    yaw: {}\n", kNames[i],
                     number(t.x()), number(t.y()), number(t.z()), number(rpy.x()), number(rpy.y()), number(rpy.z()));
  }
  return s + "  hash: " + hash + "\n";
}

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

// The text read back equals the model (times `dropped` inverse) at 64
// configurations: the reader's world is base_link, so an arm in the
// controller's base is compared through base_link_to_base.
bool reads_back(const std::string& text, const ChainModel& model, UrWorldFrame world, const Eigen::Isometry3d& dropped,
                std::string* why) {
  ChainModel back = parse_robot_text(text, model.name + "_ur.yaml");
  if (world == UrWorldFrame::Base) back.base = base_link_to_base().inverse() * back.base;
  const double to_m = metres_per_unit(model.length_unit);
  std::mt19937_64 rng(26);
  double worst = 0;
  for (int k = 0; k < 64; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    Eigen::Isometry3d expected = numeric::fk(model, q) * dropped.inverse();
    expected.translation() *= to_m;
    const Eigen::Isometry3d got = numeric::fk(back, q);
    worst = std::max({worst, (got.translation() - expected.translation()).norm() / (model.reach() * to_m),
                      Eigen::AngleAxisd(got.linear().transpose() * expected.linear()).angle()});
  }
  if (worst <= 1e-9) return true;
  return fail(why, fmt::format("the written file differs from the arm by {:.3g} of the reach", worst));
}

// E_0 ... E_{n-1} folded into the chain; E_n said in `notes` when it is not zero.
ChainModel without_tool_errors(const ChainModel& nominal, const Eigen::VectorXd& errors, std::vector<std::string>* notes) {
  ChainModel model = nominal;
  if (errors.size() == 0) return model;
  const int n = nominal.dof();
  Eigen::VectorXd arm = errors;
  const Eigen::Matrix<double, 6, 1> tool = errors.segment<6>(kErrorsPerFrame * n);
  arm.segment<6>(kErrorsPerFrame * n).setZero();
  apply_errors(model, arm);
  if (notes && tool.any()) {
    const char* unit = to_string(nominal.length_unit);
    notes->push_back(
        fmt::format("E_{} (after the last joint: the tool's offset from tool0, x y z {:.6g} {:.6g} {:.6g} {}, "
                    "rotations p r s {:.6g} {:.6g} {:.6g} rad) has no place in UR's format and is left out",
                    n, tool[0], tool[1], tool[2], unit, tool[3], tool[4], tool[5]));
  }
  return model;
}

}  // namespace

constexpr EnumWords<UrWorldFrame, 2> kUrWorldFrames = {{{UrWorldFrame::Base, "base"}, {UrWorldFrame::BaseLink, "base_link"}}};

const char* to_string(UrWorldFrame frame) { return word_of(kUrWorldFrames, frame); }
std::optional<UrWorldFrame> ur_world_frame_from_string(const std::string& word) { return value_of(kUrWorldFrames, word); }

UrWorldFrame default_ur_world_frame(const ChainModel& model) {
  return model.convention ? UrWorldFrame::Base : UrWorldFrame::BaseLink;
}

bool is_ur_hash(const std::string& hash) {
  return hash.size() > 6 && hash.rfind("calib_", 0) == 0 && hash.find_first_not_of("0123456789", 6) == std::string::npos;
}

std::optional<std::string> ur_kinematics_text(const ChainModel& nominal, const Eigen::VectorXd& errors,
                                              const UrKinematicsOptions& options, std::string* why_not,
                                              std::vector<std::string>* notes) {
  const ChainModel model = without_tool_errors(nominal, errors, notes);
  if (model.dof() != 6)
    return fail(why_not, fmt::format("UR's format has 6 joints; {} has {}", model.name, model.dof())), std::nullopt;
  for (int i = 0; i < 6; ++i) {
    if (model.joints[i].type != JointType::Revolute) {
      return fail(why_not, fmt::format("UR's format has revolute joints; joint {} is prismatic", i + 1)), std::nullopt;
    }
  }
  const UrWorldFrame world = options.world ? *options.world : default_ur_world_frame(model);
  Eigen::Isometry3d rest;
  std::vector<Eigen::Isometry3d> O = origins(model, world, rest);
  // What follows joint 6: a shift along and a turn about its axis commute with
  // it and go into wrist_3's origin; anything else is a tool transform.
  const double along = rest.translation().z(), turn = std::atan2(rest.linear()(1, 0), rest.linear()(0, 0));
  Eigen::Isometry3d kept = Eigen::Isometry3d::Identity();
  kept.translation().z() = along;
  kept.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d off = kept.inverse() * rest;
  const double lateral = off.translation().norm(), tilt = Eigen::AngleAxisd(off.linear()).angle();
  const char* unit = to_string(model.length_unit);
  if (lateral > 1e-9 * model.reach() || tilt > 1e-9) {
    const std::string what = fmt::format(
        "the robot's tip is {:.6g} {} off joint 6's axis and tilted {:.6g} rad from it "
        "(tool0 is wrist_3_link: UR's format has no tool transform)",
        lateral, unit, tilt);
    if (!options.drop_tool) return fail(why_not, what + "; give --drop-tool to write the arm without it"), std::nullopt;
    if (notes) {
      const Eigen::Vector3d t = off.translation(),
                            w = Eigen::AngleAxisd(off.linear()).angle() * Eigen::AngleAxisd(off.linear()).axis();
      notes->push_back(
          fmt::format("{}; left out: a tool transform of ({:.6g}, {:.6g}, {:.6g}) {} and a rotation vector "
                      "({:.6g}, {:.6g}, {:.6g}) rad after joint 6",
                      what, t.x(), t.y(), t.z(), unit, w.x(), w.y(), w.z()));
    }
  }
  O[5] = O[5] * kept;
  if (notes && model.tool.translation().norm() > 1e-12 * model.reach()) {
    const Eigen::Vector3d t = model.tool.translation();
    notes->push_back(
        fmt::format("the robot file's tool transform (translation {:.6g}, {:.6g}, {:.6g} {}) is part of the "
                    "exported chain: its tip is written as tool0",
                    t.x(), t.y(), t.z(), unit));
  }
  std::string hash = options.hash.empty() ? source_hash(model) : options.hash;
  if (hash.empty()) hash = "calib_" + std::to_string(std::stoull(geometry_hash(model), nullptr, 16));
  const std::string text = text_of(model, world, O, hash);
  if (!reads_back(text, model, world, options.drop_tool ? off : Eigen::Isometry3d::Identity(), why_not)) return std::nullopt;
  return text;
}

}  // namespace kinegen
