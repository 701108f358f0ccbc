// Postures for a loop of a tree (plan_commands.cpp; docs/trees.md: Planning):
// plan-poses ROBOT.urdf --loop A:B, and the postures simulate --loop draws,
// both where the camera on link A sees the target on link B by the same view
// limits (kinegen/calibration/loop_views.hpp).
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/report/simulation.hpp"

namespace kinegen::cli {

// plan-poses ROBOT [--point ... | --loop A:B ...]: postures that identify the arm (plan_commands.cpp).
void add_plan_poses(CLI::App& app, Command& command);

// The view limits and the rest of the tree, as given (empty: the default).
struct ViewOptions {
  std::string fov, range, normal;
  std::optional<double> facing_deg, clearance;
  std::vector<std::string> joints;  // --joint NAME=VALUE: joints off the loop's way
  bool none = false;                // simulate --no-view-limits
  bool given() const;
};
// --fov, --range, --facing, --target-normal, --clearance, --joint (and, for
// simulate, --no-view-limits), with their defaults and units in --help.
void add_view_options(CLI::App* command, ViewOptions& view, bool simulate);

// simulate --loop: the loop's joint values to simulate, from `configurations`
// (a postures file; a warning counts the rows the view limits refuse) or
// `count` random postures where the camera sees the target (unless --no-view-limits).
report::DrawnPostures loop_simulation_postures(const RobotArgument& robot, const ViewOptions& view,
                                               const std::string& configurations, int count, std::mt19937_64& rng);

}  // namespace kinegen::cli
