// kinegen model: the identifiability of a robot's error model (model_command.hpp).
#include "model_command.hpp"

#include <fmt/format.h>

#include <iostream>

#include "kinegen/core/tree_model.hpp"
#include "kinegen/identification/camera_identifiability.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/lost_parameters.hpp"
#include "kinegen/identification/point_identifiability.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace kinegen::cli {

namespace {

json combination_json(const IdentifiabilityReport& report, const std::vector<std::pair<int, double>>& terms) {
  json out = json::array();
  for (const auto& [j, c] : terms) out.push_back({{"parameter", report.parameters[j].name}, {"coefficient", c}});
  return out;
}

// model's text: each parameter kept or why not, how many are identifiable, and what is lost without a distance or touches.
void print_model(const ChainModel& model, const IdentifiabilityReport& report, const std::string& kind,
                 const std::vector<std::string>& lost, bool points, bool cameras, bool features) {
  const int total = static_cast<int>(report.parameters.size());
  std::cout << fmt::format("{}: error model with {} parameters (E0 after the base, E1..E{} after each link), {} "
                           "measurements\n",
                           model.name, total, model.dof(), kind);
  for (const auto& p : report.parameters) {
    if (p.kept) {
      std::cout << fmt::format("  {:<8} kept\n", p.name);
    } else {
      std::cout << fmt::format("  {:<8} eliminated ({}): {}\n", p.name, p.rule, p.explanation);
    }
  }
  if (cameras || features) {
    std::cout << fmt::format("{} of {} parameters are identifiable from camera views{}\n", report.kept.size(), total,
                             cameras ? " and touches" : " of natural features (the features absorb E_0 as a board's pose does; "
                                                        "one camera would also lose the scale)");
  } else if (points) {
    std::cout << fmt::format("{} of {} parameters are identifiable from contacts at fixed points ({} configurations held at 2 "
                             "sampled points, their positions unknown); condition number of the kept columns with the points "
                             "projected out {:.4g}\n",
                             report.kept.size(), total, report.configurations, report.condition_number);
  } else {
    std::cout << fmt::format("{} of {} parameters are identifiable (numeric rank of the full error Jacobian over {} "
                             "random configurations: {}); condition number of the scaled kept columns {:.4g}\n",
                             report.kept.size(), total, report.configurations, report.full_rank,
                             report.condition_number);
  }
  for (const std::string& l : lost) {
    std::cout << (points ? "without a known distance" : "without touches") << ", also not identifiable: " << l << "\n";
  }
}

// A loop's way, what it does not see, and what each error frame is in the tree (model --loop).
TreeChain loop_of(const RobotArgument& robot, TreeModel& tree) {
  const auto [a, b] = loop_links(robot);
  tree = load_urdf_tree(robot.file);
  return tree_chain(tree, a, b);
}

json loop_json(const RobotArgument& robot, json& parameters) {
  TreeModel tree;
  const TreeChain loop = loop_of(robot, tree);
  for (json& p : parameters) p["in_tree"] = describe_gap(tree, loop, p["frame"].get<int>());
  return {{"way", describe_way(tree, loop)}, {"not_seen", unseen_by_loop(tree, loop)}};
}

}  // namespace

int run_model(const ModelOptions& o) {
  const auto robot = load_robot(o.robot);
  const auto& model = robot->model();
  const bool points = o.measure == "points", cameras = o.measure == "cameras", features = o.measure == "features";
  const Measurement m = o.measure == "pose" ? Measurement::Pose : Measurement::Position;
  // Points: two fixed points of unknown position with a known distance between them.
  // Cameras: a camera on the tool (mount unknown) sees a fixed board (pose unknown); the tool point touches it.
  // Features: the cameras see natural features of unknown position (no touches); a board's analysis without touches.
  const IdentifiabilityReport report = points     ? analyze_point_identifiability(model, sample_point_layout(model, 2, 20, {{0, 1}}))
                                       : cameras  ? analyze_camera_identifiability(model, true)
                                       : features ? analyze_camera_identifiability(model, false)
                                                  : analyze_identifiability(model, m);
  const std::vector<std::string> lost = points    ? lost_without_distance(model, report)
                                        : cameras ? lost_without_touches(model, report)
                                                  : std::vector<std::string>{};
  const std::string kind = points     ? "fixed-point (unknown positions, one known distance)"
                           : cameras  ? "camera (board and mount unknown, tool touches on the board)"
                           : features ? "camera (natural features of unknown position seen by a stereo pair, mount unknown)"
                                      : to_string(m);
  const int total = static_cast<int>(report.parameters.size());
  if (o.json) {
    json parameters = json::array();
    for (const auto& p : report.parameters) {
      json entry = {{"name", p.name}, {"frame", p.frame}, {"kept", p.kept}};
      if (!p.kept) {
        entry["rule"] = p.rule;
        entry["explanation"] = p.explanation;
        entry["absorbed_by"] = combination_json(report, p.absorbed_by);
        entry["in_kept"] = combination_json(report, p.in_kept);
      }
      parameters.push_back(entry);
    }
    json out = {{"robot", model.name},
                {"measurement", points ? "points" : cameras ? "cameras" : features ? "features" : to_string(m)},
                {"units", {{"length", to_string(model.length_unit)}, {"angle", "rad"}}},
                {"parameters_total", total},
                {"identifiable", report.kept.size()},
                {"full_rank", report.full_rank},
                {"configurations", report.configurations},
                {"singular_values", std::vector<double>(report.singular_values.data(),
                                                        report.singular_values.data() + report.singular_values.size())},
                {"condition_number", report.condition_number},
                {"parameters", parameters}};
    if (!o.robot.loop.empty()) out["loop"] = loop_json(o.robot, out["parameters"]);
    if (points) out["lost_without_distance"] = lost;
    if (cameras) out["lost_without_touches"] = lost;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  print_model(model, report, kind, lost, points, cameras, features);
  if (!o.robot.loop.empty()) {
    TreeModel tree;
    std::cout << loop_summary(tree, loop_of(o.robot, tree));
  }
  return 0;
}

}  // namespace kinegen::cli
