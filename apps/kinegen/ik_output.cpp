#include "ik_output.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

#include "cli.hpp"

namespace kinegen::cli {

void print_ik_json(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for, bool all_turns) {
  json solutions = json::array();
  for (const auto& s : result.solutions) {
    solutions.push_back({{"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
                         {"position_residual", s.position_residual},
                         {"rotation_residual", s.rotation_residual},
                         {"within_limits", s.within_limits},
                         {"wrist_singular", s.wrist_singular},
                         {"shoulder_singular", s.shoulder_singular}});
  }
  std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"method", to_string(result.method)},
                    {"code", to_string(result.code)}, {"structure", result.structure}, {"note", result.note},
                    {"family_dimension", result.family_dimension},
                    {"reachable", result.reachable}, {"distance_outside", result.distance_outside},
                    {"unreachable", result.reachable ? "" : result.distance_outside > 0 ? "position" : "orientation"},
                    {"calibration", refined_for}, {"all_turns", all_turns}, {"solutions", solutions}, {"chosen", chosen}}
                   .dump(2)
            << "\n";
}

void print_ik_text(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for) {
  const char* unit = to_string(model.length_unit);
  if (!result.reachable && result.distance_outside > 0) {
    std::cout << fmt::format("{}: unreachable: the target lies {:.6g} {} outside the workspace\n", model.name,
                             result.distance_outside, unit);
    return;
  }
  if (!result.reachable) {  // the position is in reach: the orientation is not
    std::cout << fmt::format("{}: unreachable: the position is within reach, but not with this orientation\n", model.name);
    return;
  }
  const bool prismatic = std::any_of(model.joints.begin(), model.joints.end(),
                                     [](const Joint& j) { return j.type == JointType::Prismatic; });
  std::cout << fmt::format("{}: {} solution(s){} ({} IK{}{}{}); joint values in rad{}\n", model.name, result.solutions.size(),
                           result.family_dimension ? fmt::format(", samples of a {}-dimensional family", result.family_dimension) : "",
                           to_string(result.method), result.code == IkCode::None ? "" : ", " + std::string(to_string(result.code)) + " code",
                           result.structure.empty() ? "" : ", " + result.structure,
                           refined_for.empty() ? "" : ", refined on the calibrated arm " + refined_for,
                           prismatic ? fmt::format(" ({} for prismatic joints)", unit) : std::string());
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const auto& s = result.solutions[k];
    std::string q;
    for (int i = 0; i < s.q.size(); ++i) q += fmt::format(" {:>10.6f}", s.q[i]);  // apart even for 1e3-mm travels
    std::cout << fmt::format("  {} {}{}  residual {:.1e} {} / {:.1e} rad{}{}{}\n",
                             static_cast<int>(k) == chosen ? "*" : " ", k + 1, q, s.position_residual, unit,
                             s.rotation_residual, s.within_limits ? "" : "  OUTSIDE LIMITS",
                             s.wrist_singular ? "  wrist singular (joint 4 kept)" : "",
                             s.shoulder_singular ? "  shoulder singular" : "");
  }
  if (chosen >= 0) std::cout << fmt::format("chosen: {} (*)\n", chosen + 1);
  if (!result.note.empty()) std::cout << "note: " << result.note << "\n";
}

}  // namespace kinegen::cli
