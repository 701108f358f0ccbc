// The report of a calibration from the arm's own cameras (`kinegen calibrate
// ROBOT --images ... --report DIR`): report.html and report.json with the
// reprojection before and after, each view's reprojection RMS (plot), the
// images in which no board was found, the identified parameters and why the
// others are not (what the cameras cannot identify), the camera mount A_C and
// the board pose with their standard deviations, the joint terms, the
// correlation matrix and the calibrated arm in 3D.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/camera_arm.hpp"

namespace kinegen::report {

struct CameraReport {
  std::string images;                      // the --images pattern(s), for the title
  std::string board;                       // e.g. "9x6 corners, squares of 20 mm"
  std::vector<std::string> views;          // the image of each view, in the calibration's order
  std::vector<std::string> board_missing;  // images in which no board was found (left out)
  std::size_t touches = 0;                 // tool-point touches of board corners
  std::vector<std::string> notes;          // warnings, shown as a list
  // Natural features instead of a board (CameraViews::unknown_points): `board`
  // then describes them, and `board_missing` names the images that matched too little.
  bool features = false;
};

// A pose with its standard deviations, as report.json and `calibrate --images
// --json` give A_C and the board: {"matrix": 3 x 4 rows, "stddev_rotation_rad",
// "stddev_translation"} (sd: rotation vector x, y, z, then translation).
nlohmann::ordered_json pose_json(const Eigen::Isometry3d& T, const Eigen::Matrix<double, 6, 1>& sd);

// Writes DIR/report.html, DIR/report.json and the figures, all of them or
// none (DIR is created). Throws OutputError when DIR cannot be written.
// Returns a note for each figure gnuplot could not draw (also in the report).
[[nodiscard]] std::vector<std::string> write_camera_calibration_report(const std::string& dir, const Robot& robot,
                                                                       const CameraArmCalibration& calibration,
                                                                       const CameraReport& info);

}  // namespace kinegen::report
