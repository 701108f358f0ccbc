#include "kinegen/io/calibrated_file.hpp"

#include <cmath>

#include "kinegen/core/error_model.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen {

std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment) {
  if (!model.urdf_tip.empty()) return calibrated_urdf_text(model, errors, comment);
  ChainModel total = model;
  apply_errors(total, errors);
  // The nominal text without an `errors` section written before (always last).
  std::string text = model.source_text;
  const auto at = text.find("\n# Calibrated by kinegen");
  if (at != std::string::npos) text = text.substr(0, at + 1);
  if (!text.empty() && text.back() != '\n') text += "\n";
  const double to_file = model.file_angle_unit == AngleUnit::Degree ? 180.0 / M_PI : 1.0;
  text += "\n# Calibrated by kinegen: " + comment + "\n# Identified error parameters (translations in " +
          to_string(model.length_unit) + ", rotations in " + to_string(model.file_angle_unit) + ").\nerrors:\n";
  for (int i = 0; i < total.errors.size(); ++i) {
    if (total.errors[i] == 0) continue;
    text += "  " + error_parameter_name(i) + ": " + number_text(total.errors[i] * (is_rotation_parameter(i) ? to_file : 1.0)) + "\n";
  }
  return text;
}

}  // namespace kinegen
