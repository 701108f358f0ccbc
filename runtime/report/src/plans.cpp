// plan-poses' workflows (plans.hpp).
#include "kinegen/report/plans.hpp"

#include <fmt/format.h>

#include <random>

#include "kinegen/calibration/planning.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/report/plan_json.hpp"

namespace kinegen::report {

RunOutput plan_chain_poses(const ChainModel& model, Measurement kind, int count, ObservabilityIndex criterion, std::uint64_t seed,
                           const std::string& out) {
  check_writable({out});
  const std::vector<Eigen::VectorXd> plan = plan_poses(model, kind, count, criterion, seed);
  write_configurations(out, model, plan);
  const auto identifiable = analyze_identifiability(model, kind);
  std::mt19937_64 rng(seed + 1);
  std::vector<Eigen::VectorXd> random;
  for (int k = 0; k < count; ++k) random.push_back(random_configuration(model, rng));
  const auto planned = observability(scaled_identification_matrix(model, identifiable, plan), count);
  const auto drawn = observability(scaled_identification_matrix(model, identifiable, random), count);
  RunOutput run;
  run.json = {{"robot", model.name},
              {"poses", count},
              {"criterion", to_string(criterion)},
              {"out", out},
              {"planned", observability_json(planned)},
              {"random", observability_json(drawn)}};
  run.text = fmt::format("{}: {} poses maximizing {} for {} measurements -> {}\n", model.name, count, to_string(criterion),
                         to_string(kind), out) +
             observability_table(planned, drawn);
  return run;
}

RunOutput plan_fixed_point_poses(const ChainModel& model, const std::vector<NamedPoint>& points, int count, std::uint64_t seed,
                                 const std::string& out) {
  check_writable({out});
  const std::vector<std::vector<Eigen::VectorXd>> planned = plan_point_poses(model, points, count, seed);
  PointContacts plan;
  for (std::size_t p = 0; p < planned.size(); ++p) {
    plan.names.push_back(points[p].name);
    for (const auto& q : planned[p]) plan.q.push_back(q), plan.point.push_back(static_cast<int>(p)), plan.line.push_back(0);
  }
  write_point_contacts(out, model, plan);
  RunOutput run;
  run.json = {{"robot", model.name},
              {"units", units_json(to_string(model.length_unit))},
              {"points", plan.names},
              {"per_point", count},
              {"out", out}};
  run.text = fmt::format("{}: {} configurations at each of {} fixed points (D-optimal with the points unknown) -> {}\n",
                         model.name, count, points.size(), out);
  return run;
}

RunOutput plan_loop_postures(const LoopView& view, const TreeModel& tree, const TreeChain& loop, int count,
                             ObservabilityIndex criterion, std::uint64_t seed, const std::string& out) {
  check_writable({out});
  const LoopPlan plan = plan_loop_poses(view, count, criterion, seed);
  std::vector<Eigen::VectorXd> postures;
  for (const Eigen::VectorXd& q : plan.configurations) postures.push_back(view.posture(q));
  write_tree_postures(out, tree, loop, postures);
  const std::string way = describe_way(tree, loop);
  RunOutput run;
  const nlohmann::ordered_json rest = rest_posture_json(view);
  run.json = {{"robot", tree.robot_name},
              {"units", units_json("m")},
              {"loop", {{"a", loop.chain.urdf_base}, {"b", loop.chain.urdf_tip}, {"way", way}}},
              {"poses", count},
              {"criterion", to_string(criterion)},
              {"out", out},
              {"view", view_limits_json(view)},
              {"rest", rest},
              {"candidates", view_counts_json(plan.counts)},
              {"planned", observability_json(plan.planned)},
              {"random", observability_json(plan.random)}};
  run.text = fmt::format("{}: {} postures of the loop {} maximizing {} for target poses -> {}\n", tree.robot_name, count, way,
                         to_string(criterion), out);
  run.text += "  candidates: " + plan.counts.summary() + "\n";
  std::string off_way;
  for (const auto& [name, value] : rest.items())
    off_way += fmt::format("{}{}={:g}", off_way.empty() ? "" : ", ", name, value.get<double>());
  if (!off_way.empty()) run.text += "  joints off the way (collision test; written after the loop's): " + off_way + "\n";
  run.text +=
      fmt::format("  observability against {} random seen postures:\n", count) + observability_table(plan.planned, plan.random);
  return run;
}

}  // namespace kinegen::report
