// The C target's code generated, compiled by the system C compiler as strict
// C99 into a shared object, loaded, and held against the numeric reference and
// solve_ik (`kinegen check ROBOT --target c [--scalar float]`): the accuracy of
// each function relative to the reach.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

struct CFunctionError {
  std::string function;
  double length = 0;    // largest difference of a length (the file's unit)
  double unitless = 0;  // of a rotation entry or an angular (unitless) one
};

// The C ik against solve_ik (`kinegen ik`) on a set of targets.
struct CIkAgreement {
  int targets = 0;
  int same_count = 0;                 // targets where the C code returns solve_ik's number of solutions
  int reference_solutions = 0;        // solve_ik's solutions, and of them
  int lost = 0;                       // how many the C code does not return (the counts' difference)
  int moved = 0;                      // those the C code has none near (1e-6 rad in double, 1e-3 in float; ill-conditioned ones)
  double position = 0, rotation = 0;  // largest residual of a C solution under the reference's fk
  std::vector<double> positions;      // every C solution's position residual (for the median)
  double median_position() const;
};

struct CTargetReport {
  std::string robot, scalar, compiler;
  int samples = 0;
  std::uint64_t seed = 0;
  double reach = 0;
  double tolerance = 0;  // of fk, jacobian, frames, identification: relative to the reach, and rad
  std::vector<CFunctionError> functions;
  bool has_ik = false;
  CIkAgreement ik;                // random configurations' targets
  CIkAgreement near_singular[3];  // targets 1e-2, 1e-4, 1e-6 rad from a singular configuration
  bool pass = false;
  void judge();
};

// Where the C code comes from: `generator` is a kinegen-generate executable,
// run on the robot's source text (the chain from `base` to `tip` when given).
struct CTargetSource {
  std::string generator, base, tip;
};

// Generates, compiles (float when `single`) and checks the C code of `robot`
// at `samples` random configurations (and near singular ones for ik).
// std::invalid_argument when there is no C compiler; std::runtime_error when
// generating, compiling or loading fails.
CTargetReport check_c_target(const Robot& robot, const CTargetSource& source, bool single, int samples, std::uint64_t seed);

// The report as `kinegen check --target c` prints it: text lines, or one JSON object.
std::string c_target_text(const CTargetReport& report, const std::string& length_unit);
std::string c_target_json(const CTargetReport& report, const std::string& length_unit);

}  // namespace kinegen
