#include "kinegen/ik/ik_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "kinegen/io/batch_file.hpp"

namespace kinegen {

namespace {

using json = nlohmann::ordered_json;

json solution_json(const IkSolution& s) {
  return {{"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
          {"position_residual", s.position_residual},
          {"rotation_residual", s.rotation_residual},
          {"within_limits", s.within_limits},
          {"wrist_singular", s.wrist_singular},
          {"shoulder_singular", s.shoulder_singular}};
}

std::string solution_line(const IkSolution& s, bool chosen, std::size_t k, const char* unit) {
  std::string q;
  for (int i = 0; i < s.q.size(); ++i) q += fmt::format(" {:>10.6f}", s.q[i]);  // apart even for 1e3-mm travels
  return fmt::format("  {} {}{}  residual {:.1e} {} / {:.1e} rad{}{}{}\n", chosen ? "*" : " ", k + 1, q, s.position_residual,
                     unit, s.rotation_residual, s.within_limits ? "" : "  OUTSIDE LIMITS",
                     s.wrist_singular ? "  wrist singular (joint 4 kept)" : "", s.shoulder_singular ? "  shoulder singular" : "");
}

}  // namespace

std::string ik_result_json(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for,
                           bool all_turns) {
  json solutions = json::array();
  for (const auto& s : result.solutions) solutions.push_back(solution_json(s));
  const json out = {{"robot", model.name},
                    {"units", {{"length", to_string(model.length_unit)}, {"angle", "rad"}}},
                    {"method", to_string(result.method)},
                    {"code", to_string(result.code)},
                    {"structure", result.structure},
                    {"note", result.note},
                    {"family_dimension", result.family_dimension},
                    {"reachable", result.reachable},
                    {"distance_outside", result.distance_outside},
                    {"unreachable", result.reachable              ? ""
                                    : result.distance_outside > 0 ? "position"
                                                                  : "orientation"},
                    {"calibration", refined_for},
                    {"all_turns", all_turns},
                    {"solutions", solutions},
                    {"chosen", chosen}};
  return out.dump(2) + "\n";
}

std::string ik_result_text(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for) {
  const char* unit = to_string(model.length_unit);
  if (!result.reachable && result.distance_outside > 0) {
    return fmt::format("{}: unreachable: the target lies {:.6g} {} outside the workspace\n", model.name, result.distance_outside,
                       unit);
  }
  if (!result.reachable) {  // the position is in reach: the orientation is not
    return fmt::format("{}: unreachable: the position is within reach, but not with this orientation\n", model.name);
  }
  const bool prismatic =
      std::any_of(model.joints.begin(), model.joints.end(), [](const Joint& j) { return j.type == JointType::Prismatic; });
  std::string text = fmt::format(
      "{}: {} solution(s){} ({} IK{}{}{}); joint values in rad{}\n", model.name, result.solutions.size(),
      result.family_dimension ? fmt::format(", samples of a {}-dimensional family", result.family_dimension) : "",
      to_string(result.method), result.code == IkCode::None ? "" : ", " + std::string(to_string(result.code)) + " code",
      result.structure.empty() ? "" : ", " + result.structure,
      refined_for.empty() ? "" : ", refined on the calibrated arm " + refined_for,
      prismatic ? fmt::format(" ({} for prismatic joints)", unit) : std::string());
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    text += solution_line(result.solutions[k], static_cast<int>(k) == chosen, k, unit);
  }
  if (chosen >= 0) text += fmt::format("chosen: {} (*)\n", chosen + 1);
  if (!result.note.empty()) text += "note: " + result.note + "\n";
  return text;
}

std::string ik_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& targets, const IkOptions& options,
                          const std::optional<Eigen::VectorXd>& errors, int* unreachable) {
  const ChainModel& model = robot.model();
  std::string text = ik_batch_header(model);
  const IkSolver solver(robot);  // the closed form derived once for every row
  for (const Eigen::VectorXd& row : targets) {
    const Eigen::Isometry3d target = xyz_rpy(row.head<3>(), row.tail<3>());
    IkResult result = solver.solve(target, options);
    if (errors && result.reachable) result = refine_for_errors(robot, *errors, target, result, options);
    const int chosen = result.reachable ? choose_solution(model, result, options.current, options.weights) : -1;
    IkBatchRow line{row, static_cast<int>(result.solutions.size())};
    if (chosen >= 0) {
      const IkSolution& s = result.solutions[chosen];
      line.chosen = &s.q;
      line.position_residual = s.position_residual;
      line.rotation_residual = s.rotation_residual;
    } else if (unreachable) {
      ++*unreachable;
    }
    append_ik_batch_row(text, model, line);
  }
  return text;
}

}  // namespace kinegen
