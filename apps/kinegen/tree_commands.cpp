#include "tree_commands.hpp"

#include <iostream>

#include "kinegen/report/tree_result.hpp"

namespace kinegen::cli {

void add_tree_options(CLI::App* inputs, TreeArguments& a) {
  inputs->add_option("--tree-points", a.points,
                     "A URDF tree: points on several links seen by one instrument, CSV of URDF joint "
                     "names and the points' columns; --format names each point's link (docs/trees.md)");
  inputs->add_option("--tree-contacts", a.contacts,
                     "A URDF tree: the tools of several branches at fixed points, CSV of URDF joint "
                     "names, point and tool (the link that touched; docs/trees.md)");
}

int tree_command(const RobotArgument& robot, const TreeArguments& a, const std::string& format, const std::string& frame,
                 const std::vector<std::string>& joints, const std::string& prior, const std::string& target, bool validate,
                 bool as_json) {
  if (!robot.tip.empty() || !robot.loop.empty())
    throw UsageError("--tree-points, --tree-contacts: the chains run from --base to each link (no --tip or --loop)");
  report::TreeInputs in{robot.file,        robot.base,          a.points,        format, a.contacts,
                        frame == "sensor", held_joints(joints), Prior::Relevance};
  if (!prior.empty()) in.prior = *prior_from_string(prior);
  const report::TreeOutput out = validate ? report::validate_tree(in, target) : report::calibrate_tree(in, target);
  for (const std::string& note : out.notes) std::cerr << "note: " << note << "\n";
  std::cout << (as_json ? out.json.dump(2) + "\n" : out.text);
  return 0;
}

}  // namespace kinegen::cli
