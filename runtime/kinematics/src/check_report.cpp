// CheckReport as JSON (kinematics/check.hpp), by nlohmann's macros: one field, one key.
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "kinegen/kinematics/check.hpp"

namespace kinegen {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FunctionAgreement, function, max_abs_length, max_rel_length, max_abs_unitless, mismatches,
                                   missed, exact_mismatches, exact_solved, note, pass)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CheckReport, robot, samples, seed, reach, tolerance, functions, pass)

std::string check_report_json(const CheckReport& report) { return nlohmann::json(report).dump() + "\n"; }

CheckReport check_report_from_json(const std::string& text) {
  try {
    return nlohmann::json::parse(text).get<CheckReport>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a check report: ") + e.what());
  }
}

}  // namespace kinegen
