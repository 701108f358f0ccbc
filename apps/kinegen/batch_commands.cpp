#include <fmt/format.h>

#include <iostream>

#include "arguments.hpp"
#include "batch.hpp"
#include "cli.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen::cli {

namespace {

void emit(const std::string& text, const std::string& out) {
  if (out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(out, text);
  }
}

void append_row(std::string& text, const Eigen::VectorXd& q) {
  for (int i = 0; i < q.size(); ++i) text += (i ? "," : "") + number_text(q[i]);
}

std::string joined(const std::vector<std::string>& names) {
  std::string h;
  for (const auto& n : names) h += (h.empty() ? "" : ",") + n;
  return h;
}

// The rows one after another, as the batch calls take them.
std::vector<double> packed(const std::vector<Eigen::VectorXd>& rows, int n) {
  std::vector<double> q(rows.size() * n);
  for (std::size_t k = 0; k < rows.size(); ++k) Eigen::Map<Eigen::VectorXd>(q.data() + k * n, n) = rows[k];
  return q;
}

// The configurations file's rows outside the joint limits, said once on stderr
// (as --q warns for one configuration): how many, and the first.
void warn_outside_limits(const ChainModel& model, const std::vector<Eigen::VectorXd>& rows, const std::string& file) {
  std::size_t outside = 0, first_row = 0;
  int first_joint = -1;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) {
      if (rows[k][i] >= model.joints[i].lower && rows[k][i] <= model.joints[i].upper) continue;
      if (outside++ == 0) first_row = k, first_joint = i;
      break;
    }
  }
  if (outside == 0) return;
  const Joint& j = model.joints[first_joint];
  std::cerr << fmt::format("warning: {} of {} configurations in {} are outside the joint limits (first: line {}, joint {} "
                           "({}) = {:.6g} outside [{:.6g}, {:.6g}])\n",
                           outside, rows.size(), file, first_row + 2, first_joint + 1, j.name, rows[first_row][first_joint],
                           j.lower, j.upper);
}

}  // namespace

int run_fk_batch(const Robot& robot, const std::string& configurations, const std::string& out) {
  const ChainModel& model = robot.model();
  const auto rows = read_configurations(configurations, model);
  warn_outside_limits(model, rows, configurations);
  std::string text = joined(joint_columns(model)) + ",x,y,z,r11,r12,r13,r21,r22,r23,r31,r32,r33\n";
  text.reserve(rows.size() * (model.dof() + 12) * 24);
  std::vector<double> T(16 * rows.size());
  robot.fk_many(packed(rows, model.dof()).data(), rows.size(), T.data());  // the batch kernels
  for (std::size_t k = 0; k < rows.size(); ++k) {
    append_row(text, rows[k]);
    const double* t = T.data() + 16 * k;
    for (int i = 0; i < 3; ++i) text += "," + number_text(t[4 * i + 3]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) text += "," + number_text(t[4 * r + c]);
    text += "\n";
  }
  emit(text, out);
  return 0;
}

int run_jacobian_batch(const Robot& robot, const std::string& configurations, const std::string& out) {
  const ChainModel& model = robot.model();
  const auto rows = read_configurations(configurations, model);
  warn_outside_limits(model, rows, configurations);
  std::vector<std::string> header = joint_columns(model);
  for (int r = 1; r <= 6; ++r)
    for (int c = 1; c <= model.dof(); ++c) header.push_back("j" + std::to_string(r) + "_" + std::to_string(c));
  std::string text = joined(header) + "\n";
  const int n = model.dof();
  std::vector<double> J(6 * n * rows.size());
  robot.jacobian_many(packed(rows, n).data(), rows.size(), J.data());  // the batch kernels
  for (std::size_t k = 0; k < rows.size(); ++k) {
    append_row(text, rows[k]);
    for (int i = 0; i < 6 * n; ++i) text += "," + number_text(J[6 * n * k + i]);
    text += "\n";
  }
  emit(text, out);
  return 0;
}

int run_ik_batch(const Robot& robot, const std::string& poses, const IkOptions& options,
                 const std::optional<Eigen::VectorXd>& calibration_errors, const std::string& out) {
  const ChainModel& model = robot.model();
  const auto rows = read_rows(poses, {"x", "y", "z", "roll", "pitch", "yaw"});
  std::vector<std::string> header = {"x", "y", "z", "roll", "pitch", "yaw", "reachable", "solutions"};
  for (const auto& q : joint_columns(model)) header.push_back(q);
  header.insert(header.end(), {"position_residual", "rotation_residual"});
  std::string text = joined(header) + "\n";
  int unreachable = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {  // every target checked before any is solved
    check_target_range(rows[r].head<3>(), rows[r].tail<3>(), model, fmt::format("{} line {}", poses, r + 2));
  }
  const IkSolver solver(robot);  // the closed form derived once for every row
  for (const Eigen::VectorXd& row : rows) {
    const Eigen::Isometry3d target = xyz_rpy(row.head<3>(), row.tail<3>());
    IkResult result = solver.solve(target, options);
    if (calibration_errors && result.reachable) {
      result = refine_for_errors(robot, *calibration_errors, target, result, options);
    }
    const int chosen = result.reachable ? choose_solution(model, result, options.current, options.weights) : -1;
    append_row(text, row);
    text += std::string(",") + (chosen >= 0 ? "1" : "0") + "," + std::to_string(result.solutions.size());
    if (chosen >= 0) {
      const IkSolution& s = result.solutions[chosen];
      text += ",";
      append_row(text, s.q);
      text += "," + number_text(s.position_residual) + "," + number_text(s.rotation_residual);
    } else {
      text += std::string(model.dof() + 2, ',');
      ++unreachable;
    }
    text += "\n";
  }
  emit(text, out);
  if (unreachable) std::cerr << "kinegen ik: " << unreachable << " of " << rows.size() << " targets unreachable\n";
  return 0;
}

}  // namespace kinegen::cli
