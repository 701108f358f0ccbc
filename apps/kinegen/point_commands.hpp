// Calibration without an instrument (point_commands.cpp): calibrate and
// validate --points FILE [--distance A,B,VALUE]..., and plan-poses --point.
#pragma once

#include <string>
#include <vector>

#include "cli.hpp"
#include "parameter_options.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/point_file.hpp"

namespace kinegen::cli {

// --distance texts as known distances (UsageError naming the bad one).
std::vector<KnownDistance> parse_distances(const std::vector<std::string>& texts);

struct PointInputs {
  std::string points;                  // the contacts file
  std::vector<std::string> distances;  // --distance A,B,VALUE
  JointTermSet terms = JointTermSet::None;
  Prior prior = Prior::Relevance;
  ParameterOptions parameters;
  bool cross_validate = false;  // --cross-validate sessions: each placement held out in turn
};

// Identifies the arm and the points; writes the calibrated robot to `out` and
// the report to `report` (nothing is written when anything is refused).
int calibrate_at_fixed_points(const Robot& robot, const PointInputs& in, const std::string& out, const std::string& report,
                              bool as_json);

// The spread of every point and the error of every known distance, for the
// nominal and the calibrated arm.
int validate_at_fixed_points(const Robot& nominal, const Robot& calibrated, const PointInputs& in, bool as_json);

// plan-poses --point NAME,X,Y,Z...: `count` configurations per point, written
// as a contacts file (q1..qn,point) to drive the arm through.
int plan_fixed_point_poses(const Robot& robot, const std::vector<std::string>& points, int count, std::uint64_t seed,
                           const std::string& out, bool as_json);

}  // namespace kinegen::cli
