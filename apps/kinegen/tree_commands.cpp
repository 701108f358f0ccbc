#include "tree_commands.hpp"

#include <cmath>
#include <iostream>

#include "kinegen/io/point_file.hpp"
#include "kinegen/report/tree_result.hpp"
#include "kinegen/report/tree_simulation.hpp"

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
                 bool as_json, const std::string& report) {
  if (!robot.tip.empty() || !robot.loop.empty())
    throw UsageError("--tree-points, --tree-contacts: the chains run from --base to each link (no --tip or --loop)");
  report::TreeInputs in{robot.file,        robot.base,          a.points,        format, a.contacts,
                        frame == "sensor", held_joints(joints), Prior::Relevance};
  if (!prior.empty()) in.prior = *prior_from_string(prior);
  const report::TreeOutput out = validate ? report::validate_tree(in, target) : report::calibrate_tree(in, target, report);
  for (const std::string& note : out.notes) std::cerr << "note: " << note << "\n";
  std::cout << (as_json ? out.json.dump(2) + "\n" : out.text);
  return 0;
}

void add_tree_simulation_options(CLI::App* simulate, TreeSimulationArguments& a) {
  simulate->add_option("--tree-marker", a.markers,
                       "A URDF tree's markers seen by one instrument: LINK,X,Y,Z (metres, the link's frame); repeatable. "
                       "Writes --out and --format-out for calibrate --tree-points (docs/trees.md)");
  as_output(simulate->add_option("--format-out", a.format_out, "With --tree-marker: write the markers' format file here"));
  simulate->add_option("--frame", a.frame, "With --tree-marker: world (the base link's frame) or sensor (the instrument's own)")
      ->check(CLI::IsMember({"world", "sensor"}));
  simulate->add_option("--tree-tool", a.tools,
                       "A URDF tree's tools held at fixed points: a tool link; repeatable, with --point. Writes --out "
                       "for calibrate --tree-contacts");
  simulate->add_option("--point", a.points,
                       "With --tree-tool: a fixed point NAME,X,Y,Z (metres, the base link's frame); repeatable");
}

int simulate_tree_command(const RobotArgument& robot, const TreeSimulationArguments& a, const SimulationCommon& o) {
  if (!robot.tip.empty() || !robot.loop.empty())
    throw UsageError("--tree-marker, --tree-tool: the chains run from --base to each link (no --tip or --loop)");
  report::TreeSimulation in;
  in.robot = robot.file, in.base = robot.base, in.truth_in = o.truth_in, in.out = o.out, in.truth_out = o.truth_out;
  in.format_out = a.format_out, in.sensor = a.frame == "sensor", in.hidden = o.hidden, in.tools = a.tools;
  in.poses = o.poses, in.noise = o.noise, in.seed = o.seed;
  if (o.translation_error >= 0) in.translation_error = o.translation_error;
  if (o.rotation_error_deg >= 0) in.rotation_error = o.rotation_error_deg * M_PI / 180;
  for (const std::string& m : a.markers)
    in.markers.push_back(usage_errors([&] { return parse_named_point(m); }, "--tree-marker "));
  for (const std::string& p : a.points) in.fixed_points.push_back(usage_errors([&] { return parse_named_point(p); }, "--point "));
  const report::RunOutput run = report::simulate_tree(in);
  for (const auto& w : run.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << (o.json ? run.json.dump(2) + "\n" : run.text);
  return 0;
}

}  // namespace kinegen::cli
