#include "kinegen/identification/joint_offsets.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "kinegen/identification/parameter_levels.hpp"

namespace kinegen {

std::string joint_offsets_yaml(const ChainModel& nominal, const ChainModel& calibrated, Eigen::VectorXd eps, bool degrees,
                               std::vector<std::string>* warnings) {
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(w);
  };
  if (!eps.any()) eps = errors_between(nominal, calibrated);  // a calibrated URDF holds its geometry, not its errors
  const auto offsets = joint_offset_parameters(nominal);
  std::vector<int> known = registration_parameters(nominal, Measurement::Pose);
  std::vector<double> values;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!offsets[i]) {
      warn("no joint_offsets: joint " + nominal.joints[i].name + "'s zero offset is no single error parameter");
      return "";
    }
    known.push_back(offsets[i]->index);
    const bool angle = nominal.joints[i].type == JointType::Revolute;
    values.push_back(offsets[i]->sign * eps[offsets[i]->index] * (angle && degrees ? 180 / M_PI : 1.0));
  }
  for (int c = 0; c < eps.size(); ++c) {
    if (eps[c] != 0 && std::find(known.begin(), known.end(), c) == known.end()) {
      warn("joint_offsets: the calibration also changes " + error_parameter_name(c) +
           " (and maybe more), which a controller that takes joint offsets alone does not get (calibrate --parameters "
           "joint-offsets)");
      break;
    }
  }
  return fmt::format(
      "# The calibration's joint zero offsets (kinegen calibrate --parameters joint-offsets), one per joint, {}: the arm's\n"
      "# joint i is at q_i + joint_offsets[i] when the controller reads q_i (add them to the readings, or subtract\n"
      "# them from the controller's zero). They are already in the kinematics above: for a controller that takes\n"
      "# joint offsets alone.\njoint_offsets: [{}]\n",
      degrees ? "deg" : "rad", fmt::join(values, ", "));
}

}  // namespace kinegen
