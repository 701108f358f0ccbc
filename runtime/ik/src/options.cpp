// IkOptions::validate (ik.hpp): the options' rules, in one place for the CLI, Python and C++ callers.
#include <cmath>
#include <cstdio>
#include <string>

#include "kinegen/ik/ik.hpp"

namespace kinegen {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// "" or what is wrong with a per-joint vector of `model` (`field`: its name).
std::string joint_vector_problem(const char* field, const Eigen::VectorXd& v, const ChainModel& model) {
  if (v.size() != model.dof()) {
    return std::string(field) + ": expected " + std::to_string(model.dof()) + " values (one per joint of " + model.name +
           "), got " + std::to_string(v.size());
  }
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      return std::string(field) + ": expected finite values, got " + number(v[i]) + " for joint " + std::to_string(i + 1);
  }
  return "";
}

}  // namespace

bool IkOptions::validate(const ChainModel& model, std::string* why) const {
  auto refuse = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (current) {
    if (const std::string p = joint_vector_problem("current", *current, model); !p.empty()) return refuse(p);
  }
  if (weights.size()) {
    if (const std::string p = joint_vector_problem("weights", weights, model); !p.empty()) return refuse(p);
    for (int i = 0; i < weights.size(); ++i) {
      if (weights[i] < 0) {
        return refuse("weights: every weight must be 0 or more, got " + number(weights[i]) + " for joint " + std::to_string(i + 1));
      }
    }
  }
  if ((free_value || free_joint != -1) && model.dof() != 7) {
    return refuse(std::string(free_value ? "free_value" : "free_joint") + ": expected a 7-joint arm (a free joint to hold), got " +
                  model.name + " with " + std::to_string(model.dof()) + " joints");
  }
  if (free_value && !std::isfinite(*free_value)) return refuse("free_value: expected a finite angle, got " + number(*free_value));
  if (free_joint < -1 || free_joint >= model.dof()) {
    return refuse("free_joint: expected -1 (the robot file's or the chosen one) or a joint index 0 to " +
                  std::to_string(model.dof() - 1) + ", got " + std::to_string(free_joint));
  }
  if (seeds < 1) return refuse("seeds: expected 1 or more, got " + std::to_string(seeds));
  if (!(tolerance > 0)) return refuse("tolerance: expected a number above 0, got " + number(tolerance));
  return true;
}

}  // namespace kinegen
