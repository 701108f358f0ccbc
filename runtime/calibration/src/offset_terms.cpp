// The joint-offsets level on a loop (or any chain) whose joints' zero offsets
// are no single error parameter: a joint on a loop's way up turns about an
// axis through its origin in its parent's frame, which is no coordinate axis
// through the origin of an error frame next to it. Its offset is then a
// constant joint term (the joint's value q + c, the arm problem's column
// 3n + i: the error Jacobian's column is the joint's own column of the loop's
// Jacobian), identified with the chosen error parameters, then folded
// exactly into the error frame next to the joint, so every reader of the
// errors (the loop's fit, loop_origins and the calibrated URDF) sees the
// joint at q + c.
#include <algorithm>
#include <cmath>

#include "kinegen/core/error_model.hpp"
#include "residuals.hpp"
#include "term_selection.hpp"

namespace kinegen::calibration_detail {

namespace {

// The joint's motion by `value` (a rotation about its axis, or a translation along it).
Eigen::Isometry3d motion(const Joint& j, double value) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.type == JointType::Prismatic) {
    m.translation() = value * j.axis;
  } else {
    m.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
  }
  return m;
}

}  // namespace

std::vector<int> offset_term_columns(const Robot& robot, const ArmProblem& problem, const std::vector<int>& joints,
                                     CalibrationResult& result) {
  if (joints.empty()) return {};
  const int n = robot.model().dof();
  std::vector<int> columns;
  for (int i : joints) columns.push_back(3 * n + i);
  TermColumns usable = usable_term_columns(robot, problem, columns);
  for (TermElimination& e : usable.eliminated) {
    const int joint = std::stoi(e.name.substr(e.name.find('_') + 1)) - 1;
    e.explanation = "the zero offset of joint " + robot.model().joints[joint].name + ": " +
                    (e.rule == "geometric-dependency"
                         ? "on these poses the chosen parameters move the target as it does (a mount next to the joint "
                           "turns about the joint's axis alike): held at 0, the mount takes it"
                         : e.explanation);
  }
  result.terms_eliminated.insert(result.terms_eliminated.end(), usable.eliminated.begin(), usable.eliminated.end());
  return usable.usable;
}

std::vector<LoopCalibration::Offset> fold_offset_terms(const Robot& robot, const ArmProblem& problem, const ArmSolution& x,
                                                       CalibrationResult& result) {
  std::vector<LoopCalibration::Offset> out;
  const ChainModel& model = robot.model();
  const int n = model.dof();
  const int terms_at = static_cast<int>(problem.kept.size()) + problem.frame_size() * static_cast<int>(x.frames.size());
  for (std::size_t k = 0; k < problem.columns.size(); ++k) {
    if (problem.columns[k] < 3 * n) continue;
    const int i = problem.columns[k] - 3 * n;
    const Joint& j = model.joints[i];
    const double c = x.terms[static_cast<Eigen::Index>(k)];
    out.push_back({i, c, std::sqrt(x.covariance(terms_at + k, terms_at + k))});
    // before_i M(q + c) after_i E_i: E_i becomes after^-1 M(c) after E_i (on the way up, the joint's own
    // placement in loop_origins), or E_{i-1} becomes E_{i-1} before M(c) before^-1 (on the way down, folded into
    // the joint's origin too); the first of them that holds no identified parameter, so those keep their meaning.
    auto holds_kept = [&](int frame) {
      return std::any_of(problem.kept.begin(), problem.kept.end(), [&](int p) { return error_frame(p) == frame; });
    };
    const bool after = !holds_kept(i + 1) || holds_kept(i);
    const int frame = after ? i + 1 : i;
    const Eigen::Isometry3d E = error_isometry(result.errors.data() + kErrorsPerFrame * frame);
    const Eigen::Isometry3d F = after ? Eigen::Isometry3d(j.after.inverse() * motion(j, c) * j.after * E)
                                      : Eigen::Isometry3d(E * j.before * motion(j, c) * j.before.inverse());
    result.errors.segment<kErrorsPerFrame>(kErrorsPerFrame * frame) = error_parameters(F);
  }
  if (!out.empty()) result.rms_after = position_errors(robot, result.errors, problem.series[0], result.joint_terms).rms;
  return out;
}

}  // namespace kinegen::calibration_detail
