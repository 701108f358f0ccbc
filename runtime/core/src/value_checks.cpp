#include "kinegen/core/value_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "kinegen/core/limits.hpp"

namespace kinegen {

namespace {

// The shortest text that reads back as v (as fmt's "{}" prints it).
std::string number(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return std::string(text, ec == std::errc() ? end : text);
}

}  // namespace

double length_value_max(const ChainModel& model) { return limits::max_length(metres_per_unit(model.length_unit)); }

double joint_value_max(const ChainModel& model, int i) {
  return model.joints[i].type == JointType::Revolute ? limits::kMaxAngle : length_value_max(model);
}

const char* joint_value_unit(const ChainModel& model, int i) {
  return model.joints[i].type == JointType::Revolute ? "rad" : to_string(model.length_unit);
}

std::string joint_label(const ChainModel& model, int i) {
  return "joint " + std::to_string(i + 1) + " (" + model.joints[i].name + ")";
}

std::string joint_value_problem(const ChainModel& model, int i, double value) {
  return limits::range_problem(value, joint_value_max(model, i), joint_value_unit(model, i));
}

std::string configuration_problem(const ChainModel& model, const double* q, std::size_t rows) {
  const int n = model.dof();
  const std::size_t count = rows * static_cast<std::size_t>(n);
  // The common case in one vectorized pass: every value
  // finite and within limits::kMaxAngle, inside every joint's range.
  std::size_t outside = 0;  // a count, not a bool: GCC vectorizes this sum (0.3 ns a value on SSE2)
  for (std::size_t k = 0; k < count; ++k) outside += !(std::abs(q[k]) <= limits::kMaxAngle);
  if (outside == 0) return "";
  for (std::size_t k = 0; k < rows; ++k) {
    for (int i = 0; i < n; ++i) {
      const double v = q[k * n + i];
      const std::string problem = joint_value_problem(model, i, v);
      if (problem.empty()) continue;
      return (rows == 1 ? "" : "row " + std::to_string(k) + ": ") + joint_label(model, i) + " " + problem + ", got " + number(v);
    }
  }
  return "";
}

std::string position_problem(const ChainModel& model, const Eigen::Vector3d& p, const Eigen::Vector3d* first) {
  const char* unit = to_string(model.length_unit);
  for (int c = 0; c < 3; ++c) {
    const std::string problem = limits::range_problem(p[c], length_value_max(model), unit);
    if (!problem.empty()) return std::string(1, "xyz"[c]) + " " + problem + ", got " + number(p[c]);
  }
  if (!first || model.reach() <= 0) return "";
  const double reaches = (p - *first).norm() / model.reach();
  if (reaches <= 20) return "";
  char text[320];
  std::snprintf(text, sizeof text,
                "the measured position (%.6g, %.6g, %.6g) %s is %.0f times the arm's reach (%.6g %s) from the "
                "first row's (%.6g, %.6g, %.6g): positions are in the robot file's unit (%s)%s",
                p.x(), p.y(), p.z(), unit, reaches, model.reach(), unit, first->x(), first->y(), first->z(), unit,
                model.length_unit == LengthUnit::Metre ? "; are these millimetres?" : "");
  return text;
}

std::string target_problem(const ChainModel& model, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  for (int i = 0; i < 3; ++i) {
    const std::string problem = limits::range_problem(xyz[i], length_value_max(model), to_string(model.length_unit));
    if (!problem.empty()) return std::string("the position's ") + "xyz"[i] + " " + problem + ", got " + number(xyz[i]);
  }
  static const char* const names[] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string problem = limits::range_problem(rpy[i], limits::kMaxAngle, "rad");
    if (!problem.empty()) return std::string("the ") + names[i] + " angle " + problem + ", got " + number(rpy[i]);
  }
  return "";
}

}  // namespace kinegen
