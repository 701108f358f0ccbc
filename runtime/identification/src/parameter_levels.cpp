#include "kinegen/identification/parameter_levels.hpp"

#include <algorithm>
#include <cmath>

#include "kinegen/identification/free_frames.hpp"

namespace kinegen {

namespace {

bool contains(const std::vector<int>& v, int c) { return std::find(v.begin(), v.end(), c) != v.end(); }

// The parameter of error frame `frame` that is exactly the joint's motion about
// (revolute) or along (prismatic) `axis` through `point`, both in that frame.
std::optional<JointOffsetParameter> single_parameter(int frame, JointType type, const Eigen::Vector3d& axis,
                                                     const Eigen::Vector3d& point) {
  int along = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(axis[k]) - 1) < 1e-12) along = k;
  }
  if (along < 0) return std::nullopt;
  const double sign = axis[along] > 0 ? 1 : -1;
  if (type == JointType::Prismatic) return JointOffsetParameter{kErrorsPerFrame * frame + along, sign};
  if (axis.cross(point).norm() > 1e-12 * std::max(1.0, point.norm())) return std::nullopt;  // the axis misses the origin
  constexpr int kAbout[3] = {kErrP, kErrS, kErrR};                                          // the rotations about x, y, z
  return JointOffsetParameter{kErrorsPerFrame * frame + kAbout[along], sign};
}

}  // namespace

std::vector<std::optional<JointOffsetParameter>> joint_offset_parameters(const ChainModel& model) {
  std::vector<std::optional<JointOffsetParameter>> out;
  for (int i = 1; i <= model.dof(); ++i) {
    const Joint& j = model.joints[i - 1];
    // E_{i-1} then `before`: the axis is before's rotation of it, through before's origin.
    std::optional<JointOffsetParameter> p = single_parameter(i - 1, j.type, j.before.linear() * j.axis, j.before.translation());
    // The motion then `after` then E_i: seen from E_i, through after's inverse.
    const Eigen::Matrix3d back = j.after.linear().transpose();
    if (!p) p = single_parameter(i, j.type, back * j.axis, -(back * j.after.translation()));
    out.push_back(p);
  }
  return out;
}

std::vector<int> registration_parameters(const ChainModel& model, Measurement measurement) {
  std::vector<int> out;
  const int tool = kErrorsPerFrame * model.dof();
  for (int c = 0; c < kErrorsPerFrame; ++c) out.push_back(c);
  for (int c = 0; c < (measurement == Measurement::Pose ? kErrorsPerFrame : 3); ++c) out.push_back(tool + c);
  return out;
}

std::optional<int> error_parameter_index(const std::string& name) {
  if (name.size() < 6 || name.size() > 9 || name.rfind("eps_", 0) != 0) return std::nullopt;
  int component = -1;
  for (int c = 0; c < kErrorsPerFrame; ++c) {
    if (name[4] == kErrorComponentNames[c]) component = c;
  }
  int frame = 0;
  for (std::size_t i = 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || (i == 5 && name[i] == '0' && name.size() > 6)) return std::nullopt;
    frame = 10 * frame + (name[i] - '0');
  }
  if (component < 0) return std::nullopt;
  return kErrorsPerFrame * frame + component;
}

void apply_choice(const ChainModel& model, IdentifiabilityReport& report, const ParameterChoice& choice) {
  if (choice.everything()) return;
  std::vector<int> chosen;
  for (const ErrorParameter& p : report.parameters) {
    if ((choice.chosen.empty() || contains(choice.chosen, p.index)) && !contains(choice.fixed, p.index))
      chosen.push_back(p.index);
  }
  kept_within_chosen(model, report, chosen, "not-chosen", "outside the " + choice.level + " parameters: held at its start value");
  for (int c : choice.fixed) {
    report.parameters[c].rule = "fixed";
    report.parameters[c].explanation = "held at its start value (--fix)";
  }
}

ChoiceSummary summarize_choice(const IdentifiabilityReport& full, const IdentifiabilityReport& chosen,
                               const ParameterChoice& choice) {
  ChoiceSummary s;
  if (choice.everything()) return s;
  s.level = choice.level;
  s.identifiable_in_full = static_cast<int>(full.kept.size());
  for (int c : full.kept) {
    const ErrorParameter& p = chosen.parameters[c];
    if (!p.kept && (p.rule == "not-chosen" || p.rule == "fixed")) s.unreached.push_back(c);
  }
  return s;
}

std::string choice_summary(const ChoiceSummary& summary, const IdentifiabilityReport& chosen) {
  if (summary.identifiable_in_full == 0) return "";
  std::string text = "parameters: " + summary.level + ", " + std::to_string(chosen.kept.size()) +
                     " identified of the full model's " + std::to_string(summary.identifiable_in_full);
  if (summary.unreached.empty()) return text;
  text += "; held at their start values (the set cannot reach them): ";
  for (std::size_t i = 0; i < summary.unreached.size(); ++i)
    text += (i ? ", " : "") + chosen.parameters[summary.unreached[i]].name;
  return text;
}

}  // namespace kinegen
