// Postures for a loop of a tree (plan_commands.cpp; docs/trees.md: Planning):
// plan-poses ROBOT.urdf --loop A:B, and the postures simulate --loop draws,
// both where the camera on link A sees the target on link B by the same view
// limits (kinegen/calibration/loop_views.hpp).
#pragma once

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/report/plan_json.hpp"
#include "kinegen/identification/identifiability.hpp"

namespace kinegen::cli {

// --measure's names.
inline const std::map<std::string, Measurement> kMeasures = {{"position", Measurement::Position}, {"pose", Measurement::Pose}};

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

// plan-poses ROBOT.urdf --loop A:B --count N --out FILE: writes the postures
// (write_tree_postures) and prints what the draws refused and the plan's
// observability against as many random seen postures.
int plan_through_loop(const RobotArgument& robot, const ViewOptions& view, int count, ObservabilityIndex criterion,
                      std::uint64_t seed, const std::string& out, bool as_json);

// simulate --loop: the loop's joint values to simulate, from `configurations`
// (a postures file; a warning counts the rows the view limits refuse) or
// `count` random postures where the camera sees the target (unless --no-view-limits).
struct LoopPostures {
  std::vector<Eigen::VectorXd> q;
  json view;         // what the limits refused (JSON)
  std::string text;  // the same in words ("" without view limits)
};
LoopPostures loop_simulation_postures(const RobotArgument& robot, const ViewOptions& view, const std::string& configurations,
                                      int count, std::mt19937_64& rng);

// The observability indices (plan-poses): as JSON, and the planned / random table.
using report::observability_json;
using report::observability_table;

}  // namespace kinegen::cli
