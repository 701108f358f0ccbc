#include "kinegen/calibration/calibrated_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

ReadBack read_back(const Robot& robot, const Eigen::VectorXd& errors, const JointTerms& terms, const std::string& text,
                   const std::string& path, const std::vector<Eigen::VectorXd>& rows) {
  ChainModel reread = parse_robot_text(text, path);
  const JointTerms file_terms = reread.joint_terms;
  const auto written = with_joint_terms(numeric_robot(std::move(reread)), file_terms);
  if (written->model().dof() != robot.model().dof()) {
    throw std::logic_error("kinegen: the calibrated file of '" + robot.model().name + "' has another number of joints");
  }
  ReadBack out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    // As the calibration evaluated the fitted arm (position_errors): the robot at q + delta(q), with the errors.
    const Eigen::Isometry3d fitted = robot.fk_errors(joints_with_terms(robot, terms, rows[k]), errors);
    const Eigen::Isometry3d file = written->fk(rows[k]);
    const double p = (file.translation() - fitted.translation()).norm();
    const double r = so3::log(file.linear() * fitted.linear().transpose()).norm();
    if (std::isnan(out.position) || std::isnan(out.rotation)) break;  // nothing is worse
    if (std::isnan(p) || std::isnan(r) || p > out.position || r > out.rotation) out.row = k;
    out.position = std::isnan(p) ? p : std::max(p, out.position);
    out.rotation = std::isnan(r) ? r : std::max(r, out.rotation);
  }
  return out;
}

std::string calibrated_file_text(const Robot& robot, const CalibrationResult& result, const std::vector<Eigen::VectorXd>& rows,
                                 const std::string& path, const std::string& comment) {
  const ChainModel& model = robot.model();
  const std::string text = calibrated_robot_text(model, result.errors, result.joint_terms, comment, result.registration);
  std::vector<Eigen::VectorXd> checked = {Eigen::VectorXd::Zero(model.dof()), model.lower_limits(), model.upper_limits()};
  checked.insert(checked.end(), rows.begin(), rows.end());
  const ReadBack d = read_back(robot, result.errors, result.joint_terms, text, path, checked);
  const double tolerance = 1e-9 * std::max(1.0, model.reach());
  if (d.position <= tolerance && d.rotation <= 1e-9) return text;
  char numbers[200];
  std::snprintf(numbers, sizeof numbers, "%.3g %s and %.3g rad at %s %zu", d.position, to_string(model.length_unit), d.rotation,
                d.row < 3 ? "check configuration" : "training row", d.row < 3 ? d.row + 1 : d.row - 2);
  throw CalibrationFailure("the calibrated robot file for '" + path + "' does not reproduce the arm the calibration fitted (" +
                           numbers + "): nothing written (please report this with the robot file)");
}

}  // namespace kinegen
