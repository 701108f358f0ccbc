#include "kinegen/io/target_pose_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "csv_reader.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"

namespace kinegen {

namespace {

// Says why and throws: a column (a header cell, an array's element) or the whole set of names.
using FailAt = std::function<void(std::size_t, const std::string&)>;
using Fail = std::function<void(const std::string&)>;

std::string held_words(const std::string& pattern, const std::string& name) { return fmt::format(fmt::runtime(pattern), name); }

// Where each of the loop's joints is among `names` (-1: held), checked as both readers check the names.
std::vector<int> joint_cells(const std::vector<std::string>& names, const TreeModel& tree, const TreeChain& loop,
                             const std::map<std::string, double>& held, const HeldJointWords& words, const char* hint,
                             const FailAt& fail_at, const Fail& fail) {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (tree.joint(names[c]) < 0) fail_at(c, "'" + names[c] + "' is not a joint of " + tree.robot_name + hint);
    if (std::find(names.begin(), names.begin() + static_cast<long>(c), names[c]) != names.begin() + static_cast<long>(c)) {
      fail_at(c, "joint '" + names[c] + "' has a second column");
    }
    if (held.count(names[c]))
      fail_at(c, "joint '" + names[c] + "' has a column and a " + held_words(words.label, names[c]) + " value: give one");
  }
  std::vector<int> cells;
  for (int k = 0; k < loop.chain.dof(); ++k) {
    const std::string& name = loop.chain.joints[k].name;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end() && !held.count(name)) {
      fail("joint '" + name + "' moves the loop " + tree.links[loop.a].name + " -> " + tree.links[loop.b].name +
           " and has no column (give it one, or hold it: " + held_words(words.hint, name) + ")");
    }
    cells.push_back(it == names.end() ? -1 : static_cast<int>(it - names.begin()));
  }
  return cells;
}

void check_held(const TreeModel& tree, const TreeChain& loop, const std::map<std::string, double>& held,
                const std::function<void(const std::string&, const std::string&)>& fail) {
  for (const auto& [name, value] : held) {
    const int t = tree.joint(name);
    if (t < 0 || std::find(loop.joints.begin(), loop.joints.end(), t) == loop.joints.end()) {
      fail(name, t < 0 ? "not a joint of " + tree.robot_name : "not a moving joint of the loop's way");
    }
    if (!std::isfinite(value) || std::abs(value) > limits::kMaxAngle) fail(name, "the value must be finite and within 100");
  }
}

// A row's checks beyond each value's own range: `fail(c, reason)` with c 0, 1, 2 the position's coordinates, 3 the quaternion.
Eigen::Vector3d checked_rotation(const TreeChain& loop, const Eigen::Vector3d& position, const Eigen::Vector3d* first,
                                 const Eigen::Vector4d& xyzw, const FailAt& fail) {
  // The target is on the robot: within the loop's reach of the camera, whatever the frames.
  if (position.norm() > 10 * loop.chain.reach()) {
    fail(0, fmt::format("the target is {:.4g} m from the camera, more than 10 times the loop's reach ({:.4g} m): target "
                        "poses are in metres (millimetres given?)",
                        position.norm(), loop.chain.reach()));
  }
  if (first) {
    if (const std::string problem = position_problem(loop.chain, position, first); !problem.empty()) fail(0, problem);
  }
  if (std::abs(xyzw.norm() - 1) > 1e-3)
    fail(3, fmt::format("the quaternion (qx,qy,qz,qw) has norm {:.6g}, not 1 (within 1e-3)", xyzw.norm()));
  return so3::log(Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized().toRotationMatrix());
}

// The loop's joint values of the reader's row: from their cells, or held.
Eigen::VectorXd row_joints(const csv::Reader& in, const std::vector<int>& cells, const TreeChain& loop,
                           const std::map<std::string, double>& held) {
  Eigen::VectorXd q(loop.chain.dof());
  for (int k = 0; k < loop.chain.dof(); ++k) {
    q[k] = cells[k] < 0
               ? held.at(loop.chain.joints[k].name)
               : in.number(static_cast<std::size_t>(cells[k]), joint_value_max(loop.chain, k), joint_value_unit(loop.chain, k));
  }
  return q;
}

// Each pose value's own range: the position's coordinates (m), the quaternion's (at most 2).
constexpr double kMaxQuaternionComponent = 2;

}  // namespace

Measurements read_target_poses(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                               const std::map<std::string, double>& held, const HeldJointWords& words) {
  check_held(tree, loop, held, [&](const std::string& name, const std::string& why) {
    throw MeasurementFileError(path, 0, 0, held_words(words.label, name), why);
  });
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  const std::vector<std::string>& header = in.header();
  const std::size_t p = static_cast<std::size_t>(std::find(header.begin(), header.end(), "x") - header.begin());
  const std::vector<int> cells = joint_cells(
      {header.begin(), header.begin() + static_cast<long>(p)}, tree, loop, held, words,
      " (the header names URDF joints, then x,y,z,qx,qy,qz,qw)", [&](std::size_t c, const std::string& why) { in.fail(c, why); },
      [&](const std::string& why) { in.fail_header(why); });
  for (std::size_t i = 0; i < std::size(kTargetPoseColumns); ++i) {
    if (p + i >= header.size() || header[p + i] != kTargetPoseColumns[i]) {
      in.fail_header("expected the pose columns x,y,z,qx,qy,qz,qw after the joints (the target's pose in the camera's frame)");
    }
  }
  if (header.size() != p + std::size(kTargetPoseColumns))
    in.fail(p + std::size(kTargetPoseColumns), "unexpected column after qw");
  Measurements m;
  m.kind = Measurement::Pose;
  while (in.next()) {
    const Eigen::VectorXd q = row_joints(in, cells, loop, held);
    Eigen::Vector3d position;
    Eigen::Vector4d xyzw;
    for (int c = 0; c < 3; ++c) position[c] = in.number(p + c, limits::kMaxLengthMetres, "m");
    for (int c = 0; c < 4; ++c) xyzw[c] = in.number(p + 3 + c, kMaxQuaternionComponent, "");
    m.rotation.push_back(checked_rotation(loop, position, m.position.empty() ? nullptr : &m.position.front(), xyzw,
                                          [&](std::size_t c, const std::string& why) { in.fail(p + c, why); }));
    m.q.push_back(q);
    m.position.push_back(position);
  }
  return m;
}

std::vector<Eigen::VectorXd> read_loop_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                                                const std::map<std::string, double>& held, const HeldJointWords& words) {
  check_held(tree, loop, held, [&](const std::string& name, const std::string& why) {
    throw MeasurementFileError(path, 0, 0, held_words(words.label, name), why);
  });
  csv::Reader in(path, {}, limits::kMaxConfigurationRows);
  const std::vector<int> cells = joint_cells(
      in.header(), tree, loop, held, words, " (the header names URDF joints)",
      [&](std::size_t c, const std::string& why) { in.fail(c, why); }, [&](const std::string& why) { in.fail_header(why); });
  std::vector<Eigen::VectorXd> out;
  while (in.next()) {
    out.push_back(row_joints(in, cells, loop, held));
  }
  return out;
}

Measurements target_poses_of(const TargetPoseArrays& rows, const TreeModel& tree, const TreeChain& loop,
                             const std::map<std::string, double>& held, const HeldJointWords& words,
                             const TargetPoseArrayNames& names) {
  auto refuse = [](const std::string& what, const std::string& why) { throw std::invalid_argument(what + ": " + why); };
  check_held(tree, loop, held,
             [&](const std::string& name, const std::string& why) { refuse(held_words(words.label, name), why); });
  const std::vector<int> cells = joint_cells(
      rows.joints, tree, loop, held, words, " (the names are URDF joints)",
      [&](std::size_t c, const std::string& why) { refuse(fmt::format("{}[{}]", names.joints, c), why); },
      [&](const std::string& why) { refuse(names.joints, why); });
  const std::size_t n = rows.q.size();
  if (n == 0) refuse(names.q, "no rows (at least one is needed)");
  if (rows.position.size() != n || rows.quaternion.size() != n) {
    refuse(names.q, fmt::format("{} rows, but {} has {} and {} {}", n, names.position, rows.position.size(), names.quaternion,
                                rows.quaternion.size()));
  }
  Measurements m;
  m.kind = Measurement::Pose;
  for (std::size_t r = 0; r < n; ++r) {
    const std::string row = fmt::format("row {}", r);
    if (rows.q[r].size() != static_cast<long>(rows.joints.size())) {
      refuse(names.q,
             fmt::format("{}: {} values for the {} joints of {}", row, rows.q[r].size(), rows.joints.size(), names.joints));
    }
    Eigen::VectorXd q(loop.chain.dof());
    for (int k = 0; k < loop.chain.dof(); ++k) {
      q[k] = cells[k] < 0 ? held.at(loop.chain.joints[k].name) : rows.q[r][cells[k]];
      if (const std::string why = joint_value_problem(loop.chain, k, q[k]); !why.empty() && cells[k] >= 0) {
        refuse(names.q, fmt::format("{}: {} {}, got {}", row, joint_label(loop.chain, k), why, number_text(q[k])));
      }
    }
    for (int c = 0; c < 3; ++c) {
      if (const std::string why = limits::range_problem(rows.position[r][c], limits::kMaxLengthMetres, "m"); !why.empty()) {
        refuse(names.position, fmt::format("{}: {} {}, got {}", row, "xyz"[c], why, number_text(rows.position[r][c])));
      }
    }
    for (int c = 0; c < 4; ++c) {
      if (const std::string why = limits::range_problem(rows.quaternion[r][c], kMaxQuaternionComponent, ""); !why.empty()) {
        refuse(names.quaternion,
               fmt::format("{}: {} {}, got {}", row, kTargetPoseColumns[3 + c], why, number_text(rows.quaternion[r][c])));
      }
    }
    m.rotation.push_back(checked_rotation(
        loop, rows.position[r], r ? &rows.position.front() : nullptr, rows.quaternion[r],
        [&](std::size_t c, const std::string& why) { refuse(c < 3 ? names.position : names.quaternion, row + ": " + why); }));
    m.q.push_back(q);
    m.position.push_back(rows.position[r]);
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
    if (tree.joints[t].moves() && std::find(order.begin(), order.end(), static_cast<int>(t)) == order.end())
      order.push_back(static_cast<int>(t));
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
      in.fail(
          c, "'" + header[c] + "' is not a moving joint of " + tree.robot_name + " (the header names the joints of each posture)");
    }
    if (std::find(joint_of.begin(), joint_of.end(), t) != joint_of.end())
      in.fail(c, "joint '" + header[c] + "' has a second column");
    joint_of.push_back(t);
  }
  for (int t : loop.joints) {
    if (std::find(joint_of.begin(), joint_of.end(), t) == joint_of.end()) {
      in.fail_header("joint '" + tree.joints[t].name + "' moves the loop " + tree.links[loop.a].name + " -> " +
                     tree.links[loop.b].name + " and has no column");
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
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--joint '" + text + "': expected NAME=VALUE (radians, or metres for a prismatic joint)");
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
