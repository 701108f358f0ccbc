// The batch files of fk, jacobian and ik (io/batch_file.hpp).
#include "kinegen/io/batch_file.hpp"

#include <fmt/format.h>

#include "kinegen/io/measurement_file.hpp"

namespace kinegen {

namespace {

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

}  // namespace

std::string outside_limits_warning(const ChainModel& model, const std::vector<Eigen::VectorXd>& rows, const std::string& file) {
  std::size_t outside = 0, first_row = 0;
  int first_joint = -1;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) {
      if (rows[k][i] >= model.joints[i].lower && rows[k][i] <= model.joints[i].upper) continue;
      if (outside++ == 0) first_row = k, first_joint = i;
      break;
    }
  }
  if (outside == 0) return "";
  const Joint& j = model.joints[first_joint];
  return fmt::format(
      "{} of {} configurations in {} are outside the joint limits (first: line {}, joint {} ({}) = {:.6g} outside "
      "[{:.6g}, {:.6g}])",
      outside, rows.size(), file, first_row + 2, first_joint + 1, j.name, rows[first_row][first_joint], j.lower, j.upper);
}

std::string fk_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& rows) {
  const ChainModel& model = robot.model();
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
  return text;
}

std::string jacobian_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& rows) {
  const ChainModel& model = robot.model();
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
  return text;
}

std::vector<Eigen::VectorXd> read_ik_targets(const std::string& path) {
  return read_rows(path, {"x", "y", "z", "roll", "pitch", "yaw"});
}

std::string ik_batch_header(const ChainModel& model) {
  std::vector<std::string> header = {"x", "y", "z", "roll", "pitch", "yaw", "reachable", "solutions"};
  for (const auto& q : joint_columns(model)) header.push_back(q);
  header.insert(header.end(), {"position_residual", "rotation_residual"});
  return joined(header) + "\n";
}

void append_ik_batch_row(std::string& text, const ChainModel& model, const IkBatchRow& row) {
  append_row(text, row.target);
  text += std::string(",") + (row.chosen ? "1" : "0") + "," + std::to_string(row.solutions);
  if (row.chosen) {
    text += ",";
    append_row(text, *row.chosen);
    text += "," + number_text(row.position_residual) + "," + number_text(row.rotation_residual);
  } else {
    text += std::string(model.dof() + 2, ',');
  }
  text += "\n";
}

}  // namespace kinegen
