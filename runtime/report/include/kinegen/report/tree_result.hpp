// What a tree's calibration along several chains says (`kinegen calibrate
// ROBOT.urdf --tree-points FILE --format FMT`, `--tree-contacts FILE`;
// docs/trees.md), as JSON and as text in the one schema of every calibration
// (calibration_result.hpp): the tree's unknowns as its parameters, numbered by
// error frame of the tree (eps_x<f>: frame f of the tree's distinct frames,
// each described in the tree in "in_tree", shared frames once), the points
// identified (on their links, or fixed points in the base link's frame), the
// instrument's frame, and the section "tree": the base, each chain's way and
// residuals. Its output (the calibrated URDF of the whole tree) is checked
// before any work and written after it; and what a validation on held-out rows says.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/tree_files.hpp"
#include "kinegen/report/calibration_result.hpp"

namespace kinegen::report {

struct TreeRun {
  const TreeModel& tree;
  const std::vector<TreeChain>& chains;
  const std::vector<ChainRows>& rows;
  const TreeCalibration& result;
  TreeFrame frame = TreeFrame::World;
  std::vector<std::string> chain_names;   // each chain's point (markers) or tool link (contacts)
  std::vector<std::string> fixed_points;  // contacts: the fixed points' names
  std::vector<LinkPoint> link_points;     // markers: the points on their links
  std::string source, out;                // the measurement file, the calibrated URDF ("" when none)
  std::vector<std::string> notes;
  std::string report;  // the report's directory ("" when none)
  // markers: the registration baseline's points (tree_points_registration), stored in the calibrated URDF
  std::vector<LinkPoint> registration_points;
};

// The tree's unknowns as one result in the schema's terms (parameters eps_<c><f>).
CalibrationResult tree_result(const TreeRun& run);
nlohmann::ordered_json tree_calibration_json(const TreeRun& run);
std::string tree_calibration_text(const TreeRun& run);

// Before any work: `out` is empty or a *.urdf path that can be written
// (std::invalid_argument naming --out, or OutputError), and `report` empty or
// a directory that can be made.
void check_tree_outputs(const std::string& out, const std::string& report = "");
// After the solve: refuses one that did not converge (std::runtime_error,
// nothing written); then the calibrated URDF of the whole tree (made and
// checked first) at run.out, when given (calibrated_tree_urdf_text: markers'
// chains keep their links, their points stored; tools' points at fixed points
// folded in), and the report at run.report (tree_report.hpp). Returns the
// report's notes (figures gnuplot could not draw).
std::vector<std::string> write_tree_outputs(const TreeRun& run);

nlohmann::ordered_json tree_points_validation_json(const TreeModel& tree, const TreePointsFormat& format,
                                                   const TreePointsValidation& v);
std::string tree_points_validation_text(const TreeModel& tree, const TreePointsFormat& format, const TreePointsValidation& v);
nlohmann::ordered_json tree_contacts_validation_json(const TreeModel& tree, const TreeContacts& contacts,
                                                     const TreeContactsValidation& v);
std::string tree_contacts_validation_text(const TreeModel& tree, const TreeContacts& contacts, const TreeContactsValidation& v);

// The commands' workflow (the CLI's calibrate and validate with --tree-points
// or --tree-contacts): the URDF read whole, the files read with every input
// check, the outputs checked before the solve and written after it.
struct TreeInputs {
  std::string robot;                   // the tree's URDF
  std::string base;                    // the chains' first link ("": the tree's root)
  std::string points, format;          // points on several links (--tree-points, --format)
  std::string contacts;                // or contacts of several tools at fixed points (--tree-contacts)
  bool sensor = false;                 // the points in the instrument's own frame (--frame sensor)
  std::map<std::string, double> held;  // joints the file has no column for (--joint)
  Prior prior = Prior::Relevance;
};
struct TreeOutput {
  nlohmann::ordered_json json;
  std::string text;
  std::vector<std::string> notes;  // the readers' (columns ignored, rows skipped)
};
// Calibrates the tree and writes the calibrated URDF to `out` and the report to `report` ("": none).
TreeOutput calibrate_tree(const TreeInputs& in, const std::string& out, const std::string& report = "");
// Validates `calibration` (a URDF calibrate_tree wrote) on the held-out rows of `in`.
TreeOutput validate_tree(const TreeInputs& in, const std::string& calibration);

}  // namespace kinegen::report
