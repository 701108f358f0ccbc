// calibrate, validate ROBOT.urdf --tree-points FILE --format FMT | --tree-contacts FILE (docs/trees.md).
#pragma once

#include "cli.hpp"

namespace kinegen::cli {
struct TreeArguments {
  std::string points, contacts;
  bool given() const { return !points.empty() || !contacts.empty(); }
};
void add_tree_options(CLI::App* inputs, TreeArguments& a);
// `target`: calibrate's --out, or validate's --calibration (with `validate`).
int tree_command(const RobotArgument& robot, const TreeArguments& a, const std::string& format, const std::string& frame,
                 const std::vector<std::string>& joints, const std::string& prior, const std::string& target, bool validate,
                 bool as_json);
}  // namespace kinegen::cli
