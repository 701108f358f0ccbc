#include "kinegen/io/target_pose_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "csv_reader.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen {

namespace {

// Where each of the loop's joints is in the header (-1: held), and the first pose column.
struct Layout {
  std::vector<int> joint_cell;
  std::size_t pose_start = 0;
};

Layout header_layout(const csv::Reader& in, const TreeModel& tree, const TreeChain& loop, const std::map<std::string, double>& held) {
  const std::vector<std::string>& header = in.header();
  Layout layout;
  const auto x = std::find(header.begin(), header.end(), "x");
  layout.pose_start = static_cast<std::size_t>(x - header.begin());
  for (std::size_t c = 0; c < layout.pose_start; ++c) {
    if (tree.joint(header[c]) < 0) in.fail(c, "'" + header[c] + "' is not a joint of " + tree.robot_name + " (the header names URDF joints, then x,y,z,qx,qy,qz,qw)");
    if (std::find(header.begin(), header.begin() + static_cast<long>(c), header[c]) != header.begin() + static_cast<long>(c)) {
      in.fail(c, "joint '" + header[c] + "' has a second column");
    }
    if (held.count(header[c])) in.fail(c, "joint '" + header[c] + "' has a column and a --joint value: give one");
  }
  const std::size_t pose_columns = std::size(kTargetPoseColumns);
  for (std::size_t i = 0; i < pose_columns; ++i) {
    if (layout.pose_start + i >= header.size() || header[layout.pose_start + i] != kTargetPoseColumns[i]) {
      in.fail_header("expected the pose columns x,y,z,qx,qy,qz,qw after the joints (the target's pose in the camera's frame)");
    }
  }
  if (header.size() != layout.pose_start + pose_columns) in.fail(layout.pose_start + pose_columns, "unexpected column after qw");
  for (int k = 0; k < loop.chain.dof(); ++k) {
    const std::string& name = loop.chain.joints[k].name;
    const auto it = std::find(header.begin(), header.begin() + static_cast<long>(layout.pose_start), name);
    if (it == header.begin() + static_cast<long>(layout.pose_start) && !held.count(name)) {
      in.fail_header("joint '" + name + "' moves the loop " + tree.links[loop.a].name + " -> " + tree.links[loop.b].name +
                     " and has no column (give it one, or hold it: --joint " + name + "=VALUE)");
    }
    layout.joint_cell.push_back(it == header.begin() + static_cast<long>(layout.pose_start) ? -1 : static_cast<int>(it - header.begin()));
  }
  return layout;
}

void check_held(const std::string& path, const TreeModel& tree, const TreeChain& loop, const std::map<std::string, double>& held) {
  for (const auto& [name, value] : held) {
    const int t = tree.joint(name);
    if (t < 0 || std::find(loop.joints.begin(), loop.joints.end(), t) == loop.joints.end()) {
      throw MeasurementFileError(path, 0, 0, "--joint " + name,
                                 t < 0 ? "not a joint of " + tree.robot_name : "not a moving joint of the loop's way");
    }
    if (!std::isfinite(value) || std::abs(value) > limits::kMaxAngle) {
      throw MeasurementFileError(path, 0, 0, "--joint " + name, "the value must be finite and within 100");
    }
  }
}

}  // namespace

Measurements read_target_poses(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                               const std::map<std::string, double>& held) {
  check_held(path, tree, loop, held);
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  const Layout layout = header_layout(in, tree, loop, held);
  Measurements m;
  m.kind = Measurement::Pose;
  const double max_length = limits::kMaxLengthMetres;
  while (in.next()) {
    Eigen::VectorXd q(loop.chain.dof());
    for (int k = 0; k < loop.chain.dof(); ++k) {
      const int cell = layout.joint_cell[k];
      q[k] = cell < 0 ? held.at(loop.chain.joints[k].name)
                      : in.number(static_cast<std::size_t>(cell), joint_value_max(loop.chain, k), joint_value_unit(loop.chain, k));
    }
    const std::size_t p = layout.pose_start;
    const Eigen::Vector3d position(in.number(p, max_length, "m"), in.number(p + 1, max_length, "m"), in.number(p + 2, max_length, "m"));
    // The target is on the robot: within the loop's reach of the camera, whatever the frames.
    if (position.norm() > 10 * loop.chain.reach()) {
      in.fail(p, fmt::format("the target is {:.4g} m from the camera, more than 10 times the loop's reach ({:.4g} m): target "
                             "poses are in metres (millimetres given?)", position.norm(), loop.chain.reach()));
    }
    if (!m.position.empty()) csv::check_plausible_position(in, p, position, m.position.front(), loop.chain);
    const Eigen::Vector4d xyzw(in.number(p + 3, 2, ""), in.number(p + 4, 2, ""), in.number(p + 5, 2, ""), in.number(p + 6, 2, ""));
    if (std::abs(xyzw.norm() - 1) > 1e-3) {
      in.fail(p + 3, fmt::format("the quaternion (qx,qy,qz,qw) has norm {:.6g}, not 1 (within 1e-3)", xyzw.norm()));
    }
    const Eigen::Quaterniond rotation(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    m.q.push_back(q);
    m.position.push_back(position);
    m.rotation.push_back(so3::log(rotation.normalized().toRotationMatrix()));
  }
  return m;
}

void write_target_poses(const std::string& path, const ChainModel& loop, const Measurements& m) {
  std::ostringstream text;
  for (const Joint& j : loop.joints) text << j.name << ",";
  text << "x,y,z,qx,qy,qz,qw\n";
  for (std::size_t k = 0; k < m.size(); ++k) {
    for (int i = 0; i < m.q[k].size(); ++i) text << number_text(m.q[k][i]) << ",";
    const Eigen::Quaterniond r(so3::exp(m.rotation[k]));
    for (double v : {m.position[k].x(), m.position[k].y(), m.position[k].z(), r.x(), r.y(), r.z()}) text << number_text(v) << ",";
    text << number_text(r.w()) << "\n";
  }
  write_file_atomically(path, text.str());
}

void write_tree_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                         const std::vector<Eigen::VectorXd>& postures) {
  std::vector<int> order = loop.joints;
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    if (tree.joints[t].moves() && std::find(order.begin(), order.end(), static_cast<int>(t)) == order.end()) order.push_back(static_cast<int>(t));
  }
  std::ostringstream text;
  for (std::size_t c = 0; c < order.size(); ++c) text << (c ? "," : "") << tree.joints[order[c]].name;
  text << "\n";
  for (const Eigen::VectorXd& posture : postures) {
    for (std::size_t c = 0; c < order.size(); ++c) text << (c ? "," : "") << number_text(posture[order[c]]);
    text << "\n";
  }
  write_file_atomically(path, text.str());
}

std::vector<Eigen::VectorXd> read_tree_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                                                const Eigen::VectorXd& rest) {
  csv::Reader in(path, {}, limits::kMaxConfigurationRows);
  const std::vector<std::string>& header = in.header();
  std::vector<int> joint_of;  // the tree joint of each column
  for (std::size_t c = 0; c < header.size(); ++c) {
    const int t = tree.joint(header[c]);
    if (t < 0 || !tree.joints[t].moves()) {
      in.fail(c, "'" + header[c] + "' is not a moving joint of " + tree.robot_name + " (the header names the joints of each posture)");
    }
    if (std::find(joint_of.begin(), joint_of.end(), t) != joint_of.end()) in.fail(c, "joint '" + header[c] + "' has a second column");
    joint_of.push_back(t);
  }
  for (int t : loop.joints) {
    if (std::find(joint_of.begin(), joint_of.end(), t) == joint_of.end()) {
      in.fail_header("joint '" + tree.joints[t].name + "' moves the loop " + tree.links[loop.a].name + " -> " + tree.links[loop.b].name +
                     " and has no column");
    }
  }
  std::vector<Eigen::VectorXd> postures;
  while (in.next()) {
    Eigen::VectorXd posture = rest;
    for (std::size_t c = 0; c < joint_of.size(); ++c) {
      const bool revolute = tree.joints[joint_of[c]].kind == TreeJointKind::Revolute;
      posture[joint_of[c]] = in.number(c, revolute ? limits::kMaxAngle : limits::kMaxLengthMetres, revolute ? "rad" : "m");
    }
    postures.push_back(posture);
  }
  return postures;
}

Eigen::VectorXd loop_values(const TreeChain& loop, const Eigen::VectorXd& posture) {
  Eigen::VectorXd q(static_cast<int>(loop.joints.size()));
  for (std::size_t k = 0; k < loop.joints.size(); ++k) q[static_cast<int>(k)] = posture[loop.joints[k]];
  return q;
}

std::pair<std::string, double> parse_joint_value(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--joint '" + text + "': expected NAME=VALUE (radians, or metres for a prismatic joint)");
  double value = 0;
  std::size_t used = 0;
  try {
    value = std::stod(text.substr(eq + 1), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() - eq - 1 || !std::isfinite(value)) {
    throw std::invalid_argument("--joint '" + text + "': '" + text.substr(eq + 1) + "' is not a number");
  }
  return {text.substr(0, eq), value};
}

}  // namespace kinegen
