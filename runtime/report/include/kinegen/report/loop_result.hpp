// What a loop calibration says (`kinegen calibrate ROBOT.urdf --loop A:B
// --target-poses FILE`, Python's calibrate_loop), as JSON and as text, in the
// one schema of every calibration (calibration_result.hpp): its parameters with
// what each is in the tree ("in_tree"), the eliminated ones and why, and the
// section "loop": the way and the fits of the nominal, registered and
// calibrated loop; its outputs (the calibrated URDF, the HTML report:
// loop_report.hpp) checked before any work and written after it; and what a
// validation on held-out poses says. The CLI and Python call these;
// docs/calibration-json.md and docs/trees.md describe the schema.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/loop.hpp"
#include "kinegen/calibration/loop_cameras.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/report/calibration_result.hpp"

namespace kinegen::report {

struct LoopRun {
  const TreeModel& tree;
  const TreeChain& loop;
  const LoopCalibration& result;
  const Measurements& poses;  // the target poses it was fitted to
  std::string source;         // where they came from (the target-pose file)
  std::string out;            // the calibrated URDF to write, or ""
  std::vector<std::string> warnings;
  std::string report;  // the report's directory, or "" (for the summary's outputs)
};

nlohmann::ordered_json loop_fit_json(const LoopFit& fit);
CalibrationSummary loop_calibration_summary(const LoopRun& run);
nlohmann::ordered_json loop_calibration_json(const LoopRun& run);
std::string loop_calibration_text(const LoopRun& run);

// How a caller's messages name its outputs: the CLI's options, Python's arguments.
struct LoopOutputNames {
  std::string out = "--out", report = "--report";
};
// Before any work: `out` is empty or a *.urdf path that can be written (a
// loop's calibration is the whole tree's URDF), `report` empty or a directory
// that can be made. Throws std::invalid_argument naming the argument, or OutputError.
void check_loop_outputs(const std::string& out, const std::string& report, const LoopOutputNames& names = {});
// After the solve: refuses one that did not converge (std::runtime_error,
// nothing written); then the report in `report` (all of its files or none:
// loop_report.hpp) and the calibrated URDF of the whole tree at run.out, when
// given. Returns a note for each figure gnuplot could not draw.
[[nodiscard]] std::vector<std::string> write_loop_outputs(const LoopRun& run, const std::string& report);

// A validation on held-out target poses (calibration/loop.hpp: validate_loop).
nlohmann::ordered_json loop_validation_json(const TreeModel& tree, const TreeChain& loop, const LoopValidation& v);
std::string loop_validation_text(const TreeModel& tree, const TreeChain& loop, const LoopValidation& v);

// A loop calibrated from its camera's images of a board (`kinegen calibrate
// ROBOT.urdf --loop A:B --images ...`): the parameters identified on the loop
// B:A with what each is in the tree, the reprojection, the camera's mount on
// its link and the board's on its own, and where the outputs went.
struct LoopCameraRun {
  const TreeModel& tree;
  const TreeChain& loop;      // A:B
  const TreeChain& reversed;  // B:A
  const LoopCameraCalibration& result;
  std::size_t views = 0;
  std::vector<std::string> board_missing;
  std::string images, board;  // the pattern and the board's description
  std::string out, cameras;   // the calibrated URDF ("" when none) and the camera file written
};
CalibrationSummary loop_camera_summary(const LoopCameraRun& run);
nlohmann::ordered_json loop_camera_json(const LoopCameraRun& run);
std::string loop_camera_text(const LoopCameraRun& run);

}  // namespace kinegen::report
