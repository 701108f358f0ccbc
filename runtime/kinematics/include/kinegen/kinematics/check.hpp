// Agreement of a compiled-in robot's generated code with the numeric reference
// (the `kinegen check` command and the test suite use it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

struct FunctionAgreement {
  std::string function;         // "fk", "jacobian", "frames", "error_jacobian", "error_jacobian_fd", "ik"
  double max_abs_length = 0;    // largest difference of a length (length unit); ik: of fk(ik(T)) from T
  double max_rel_length = 0;    // the same divided by the robot's reach
  double max_abs_unitless = 0;  // largest difference of a rotation or angular entry
  int mismatches = 0;           // ik: targets whose solution count differs from the run-time solver's
  int missed = 0;               // ik: targets whose own configuration is not among the solutions
  // ik of a calibrated arm (its nominal structure's closed form, polished):
  // targets whose solution count differs from the exact method's (the general
  // 6R elimination on the calibrated chain), and those it sent to the exact
  // method itself; -1 and 0 for other arms.
  int exact_mismatches = -1;
  int exact_solved = 0;
  std::string note = {};  // ik: why it was not checked (no closed form)
  bool pass = false;
};

struct CheckReport {
  std::string robot;
  int samples = 0;
  std::uint64_t seed = 0;
  double reach = 0;
  double tolerance = 0;  // on max_rel_length and max_abs_unitless
  std::vector<FunctionAgreement> functions;
  bool pass = false;
};

// Evaluates `generated` (a robot with backend "generated") and the numeric
// reference of the same model at `samples` random configurations inside the
// limits and reports the largest differences of every function. The generated
// error Jacobian is also compared with central differences of the generated
// fk_errors ("error_jacobian_fd", tolerance 1e-6 relative: differencing error).
CheckReport check_against_reference(const Robot& generated, int samples, std::uint64_t seed, double tolerance = 1e-12);

// A report as one JSON object (every field, by its name) and back: how a
// checker program built outside kinegen hands its report to `kinegen check`.
// check_report_from_json throws std::invalid_argument for text that is not
// such an object.
std::string check_report_json(const CheckReport& report);
CheckReport check_report_from_json(const std::string& text);

}  // namespace kinegen
