// calibrate, validate ROBOT.urdf --tree-points FILE --format FMT | --tree-contacts FILE (docs/trees.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli.hpp"

namespace kinegen::cli {
struct TreeArguments {
  std::string points, contacts;
  bool given() const { return !points.empty() || !contacts.empty(); }
};
void add_tree_options(CLI::App* inputs, TreeArguments& a);
// `target`: calibrate's --out, or validate's --calibration (with `validate`); `report`: calibrate's --report.
int tree_command(const RobotArgument& robot, const TreeArguments& a, const std::string& format, const std::string& frame,
                 const std::vector<std::string>& joints, const std::string& prior, const std::string& target, bool validate,
                 bool as_json, const std::string& report = "");

// simulate ROBOT.urdf --tree-marker LINK,X,Y,Z... --format-out FMT | --tree-tool LINK... --point NAME,X,Y,Z...
struct TreeSimulationArguments {
  std::vector<std::string> markers, tools, points;
  std::string format_out, frame = "world";
  bool given() const { return !markers.empty() || !tools.empty() || !format_out.empty(); }
};
void add_tree_simulation_options(CLI::App* simulate, TreeSimulationArguments& a);
// simulate's options a tree's simulation shares with a chain's (translation_error, rotation_error_deg < 0: the tree's defaults).
struct SimulationCommon {
  std::string out, truth_in, truth_out;
  int poses = 60;
  double noise = 0, hidden = 0;
  std::uint64_t seed = 1;
  double translation_error = -1, rotation_error_deg = -1;
  bool json = false;
};
int simulate_tree_command(const RobotArgument& robot, const TreeSimulationArguments& a, const SimulationCommon& o);
}  // namespace kinegen::cli
