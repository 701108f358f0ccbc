#include "kinegen/view/scene.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "kinegen/identification/identifiability.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "meshes.hpp"

namespace kinegen::view {

Scene scene_of(const ChainModel& nominal) {
  Scene scene;
  scene.nominal = nominal;
  scene.source_name = std::filesystem::path(nominal.source_path).filename().string();
  if (scene.source_name.empty()) scene.source_name = nominal.name;
  scene.q = Eigen::VectorXd::Zero(nominal.dof());
  for (int i = 0; i < nominal.dof(); ++i) {
    scene.q[i] = std::min(std::max(0.0, nominal.joints[i].lower), nominal.joints[i].upper);
  }
  add_meshes(scene);
  return scene;
}

Scene loop_scene_of(const TreeModel& tree, const TreeChain& loop, const Eigen::VectorXd& q) {
  Scene scene = scene_of(loop.chain);
  scene.source_name = std::filesystem::path(tree.source_path).filename().string();
  Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.joints.size()));
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    if (tree.joints[t].moves()) values[t] = std::min(std::max(0.0, tree.joints[t].lower), tree.joints[t].upper);
  }
  if (q.size() == loop.chain.dof()) scene.q = q;
  for (int k = 0; k < loop.chain.dof(); ++k) values[loop.joints[k]] = scene.q[k];
  scene.tree = TreeLoop{tree, loop, values};
  return scene;
}

void set_calibration(Scene& scene, const ChainModel& calibrated, const Eigen::VectorXd& eps) {
  scene.calibrated = calibrated;
  const ChainModel& model = scene.nominal;
  const IdentifiabilityReport position = analyze_identifiability(model, Measurement::Position);
  bool pose = false;
  scene.identified.clear();
  for (int i = 0; i < eps.size(); ++i) {
    if (eps[i] == 0) continue;
    pose = pose || !position.parameters[i].kept;
    scene.identified.push_back({error_parameter_name(i), eps[i], is_rotation_parameter(i) ? "rad" : to_string(model.length_unit)});
  }
  const IdentifiabilityReport report = pose ? analyze_identifiability(model, Measurement::Pose) : position;
  scene.measurement = pose ? "pose" : "position";
  scene.eliminated.clear();
  for (const ErrorParameter& p : report.parameters) {
    if (!p.kept) scene.eliminated.push_back({p.name, p.rule + ": " + p.explanation});
  }
  if (!calibrated.joint_terms.empty()) {
    scene.notes.push_back(
        "the calibrated arm is drawn with its joint terms (compliance, sine, cosine), as "
        "kinegen fk CALIBRATED_FILE computes it");
  }
}

void set_solutions(Scene& scene, const Eigen::Isometry3d& target, const IkResult& result, int chosen) {
  scene.target = target;
  scene.solutions.clear();
  for (std::size_t i = 0; i < result.solutions.size(); ++i) {
    const IkSolution& s = result.solutions[i];
    scene.solutions.push_back({s.q, s.within_limits, s.wrist_singular || s.shoulder_singular, static_cast<int>(i) == chosen});
  }
  scene.notes.push_back(result.solutions.empty()
                            ? "kinegen ik finds no solution of the target" + std::string(result.reachable ? "" : " (out of reach)")
                            : fmt::format("{} IK solutions of the target ({} IK); ghosts: green chosen, red outside the "
                                          "limits, orange singular",
                                          result.solutions.size(), to_string(result.method)));
}

void set_calibration(Scene& scene, const Eigen::VectorXd& eps, const JointTerms& terms) {
  ChainModel calibrated = scene.nominal;
  apply_errors(calibrated, eps);
  calibrated.joint_terms = terms;
  set_calibration(scene, calibrated, eps);
}

void set_target(Scene& scene, const Robot& arm, const Eigen::VectorXd& eps, const Eigen::Isometry3d& target) {
  IkOptions options;
  options.current = scene.q;
  IkResult result = solve_ik(arm, target, options);
  if (result.reachable && eps.any()) result = refine_for_errors(arm, eps, target, result, options);
  set_solutions(scene, target, result, choose_solution(arm.model(), result, options.current));
}

void add_points(Scene& scene, const Measurements& m, const Robot& nominal, const std::string& source) {
  std::unique_ptr<Robot> calibrated;
  if (scene.calibrated) calibrated = with_joint_terms(numeric_robot(*scene.calibrated), scene.calibrated->joint_terms);
  const Robot& arm = calibrated ? *calibrated : nominal;
  for (std::size_t i = 0; i < m.size(); ++i) {
    scene.points.push_back({m.q[i], m.position[i], nominal.fk(m.q[i]).translation(), arm.fk(m.q[i]).translation()});
  }
  scene.notes.push_back(fmt::format("{} measured points from {}, {}{}", m.size(), source,
                                    scene.tree ? "target positions in the camera's frame (link A), drawn from its pose at the "
                                                 "shown posture"
                                               : "in the robot's base frame",
                                    scene.calibrated && !scene.calibrated->joint_terms.empty()
                                        ? "; the residuals after calibration include the joint terms"
                                        : ""));
}

std::string scene_summary(const Scene& scene, const std::string& path, std::size_t bytes) {
  std::string text = fmt::format("wrote {} ({:.0f} KB): {}, {} joints{}{}{}\n", path, bytes / 1024.0, scene.nominal.name,
                                 scene.nominal.dof(), scene.calibrated ? ", nominal and calibrated" : "",
                                 scene.target ? fmt::format(", {} IK solutions", scene.solutions.size()) : "",
                                 scene.points.empty() ? "" : fmt::format(", {} measured points", scene.points.size()));
  for (const std::string& n : scene.notes) text += "  " + n + "\n";
  return text;
}

}  // namespace kinegen::view
