// The report of a tree calibrated along several chains (`kinegen calibrate
// ROBOT.urdf --tree-points FILE --format FMT | --tree-contacts FILE --report
// DIR`): report.html and report.json with each chain's way and residuals
// before and after, each row's residual (plotted), what the shared frames are,
// the identified parameters with what their frame is in the tree and why the
// others are not identified, the instrument's frame or the fixed points with
// their standard deviations, the correlation matrix, and the tree in 3D (the
// first chain's way over it, with its measured points).
#pragma once

#include <string>
#include <vector>

#include "kinegen/report/tree_result.hpp"

namespace kinegen::report {

// Writes DIR/report.html, DIR/report.json and the figures, all of them or
// none (DIR is created). Throws OutputError when DIR cannot be written.
// Returns a note for each figure gnuplot could not draw (also in the report).
[[nodiscard]] std::vector<std::string> write_tree_report(const std::string& dir, const TreeRun& run);

}  // namespace kinegen::report
