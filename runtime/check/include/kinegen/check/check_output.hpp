// The report of `kinegen check` on the C++ code (kinematics/check.hpp: a
// compiled-in robot, or a robot file through check_robot_file) as the command
// prints it: text lines, or one JSON object with the units.
#pragma once

#include <string>

#include "kinegen/kinematics/check.hpp"

namespace kinegen {

std::string check_report_text(const CheckReport& report, const std::string& length_unit);
std::string check_report_output_json(const CheckReport& report, const std::string& length_unit);

}  // namespace kinegen
