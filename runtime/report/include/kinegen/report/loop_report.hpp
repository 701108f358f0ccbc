// The report of a loop calibration (`kinegen calibrate ROBOT.urdf --loop A:B
// --target-poses FILE --report DIR`): report.html and report.json with the
// loop's way and what it cannot see, the target-pose fits of the nominal,
// registered (the two mounts alone) and calibrated loop, each posture's
// position and rotation residuals before and after (plots), what each error
// frame is in the tree, the identified parameters with their standard
// deviations and why the others are not identified, the registration
// baseline, the correlation matrix, and the tree in 3D (the loop's way over
// it, the camera and target frames, the measured target positions).
#pragma once

#include <string>
#include <vector>

#include "kinegen/report/loop_result.hpp"

namespace kinegen::report {

// Writes DIR/report.html, DIR/report.json and the figures, all of them or
// none (DIR is created). Throws OutputError when DIR cannot be written.
// Returns a note for each figure gnuplot could not draw (also in the report).
[[nodiscard]] std::vector<std::string> write_loop_report(const std::string& dir, const LoopRun& run);

}  // namespace kinegen::report
