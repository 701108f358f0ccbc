#include "kinegen/ik/turns.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solution_tools.hpp"

namespace kinegen {

namespace {

constexpr double kTurn = 2 * M_PI;
constexpr double kSlack = 1e-12;  // as fit_joint_limits: a value on a limit is inside

bool turns_apply(const Joint& joint) {
  return joint.type == JointType::Revolute && std::isfinite(joint.lower) && std::isfinite(joint.upper);
}

// The copies value + 2 pi k inside [lower, upper], from the lowest.
std::vector<double> copies_inside(const Joint& joint, double value) {
  std::vector<double> out;
  const double k_low = std::ceil((joint.lower - kSlack - value) / kTurn);
  for (double k = k_low; value + k * kTurn <= joint.upper + kSlack; ++k) out.push_back(value + k * kTurn);
  return out;
}

}  // namespace

double nearest_turn(const Joint& joint, double value, double reference) {
  if (!turns_apply(joint)) return value;
  const std::vector<double> inside = copies_inside(joint, value);
  if (inside.empty()) return value + kTurn * std::round((reference - value) / kTurn);
  double best = inside.front();
  for (double v : inside) {
    if (std::abs(v - reference) < std::abs(best - reference)) best = v;
  }
  return best;
}

void turn_toward(const ChainModel& model, IkResult& result, const Eigen::VectorXd& reference, int keep) {
  for (IkSolution& s : result.solutions) {
    for (int i = 0; i < model.dof(); ++i) {
      if (i != keep) s.q[i] = nearest_turn(model.joints[i], s.q[i], reference[i]);
    }
  }
}

IkResult all_turns(const Robot& robot, const Eigen::Isometry3d& target, const IkResult& result, bool position_only,
                   const std::optional<Eigen::VectorXd>& errors, std::size_t max_solutions) {
  const ChainModel& model = robot.model();
  IkResult out = result;
  out.solutions.clear();
  for (const IkSolution& s : result.solutions) {
    std::vector<std::vector<double>> values(model.dof());
    std::size_t count = 1;
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& joint = model.joints[i];
      if (joint.type == JointType::Revolute && !turns_apply(joint)) {
        throw std::invalid_argument("every turn: joint " + std::to_string(i + 1) + " (" + joint.name +
                                    ") is revolute without finite limits, so its 2 pi copies are endless");
      }
      values[i] = turns_apply(joint) ? copies_inside(joint, s.q[i]) : std::vector<double>{};
      if (values[i].empty()) values[i] = {s.q[i]};
      count *= values[i].size();
    }
    if (out.solutions.size() + count > max_solutions) {
      throw std::invalid_argument("every turn: more than " + std::to_string(max_solutions) + " solutions within the joint limits");
    }
    // Odometer over the joints' copies.
    std::vector<std::size_t> at(model.dof(), 0);
    for (std::size_t n = 0; n < count; ++n) {
      Eigen::VectorXd q(model.dof());
      for (int i = 0; i < model.dof(); ++i) q[i] = values[i][at[i]];
      const Eigen::Isometry3d reached = errors ? robot.fk_errors(q, *errors) : robot.fk(q);
      IkSolution copy = ik_tools::make_solution(robot, q, target, position_only, reached);
      copy.wrist_singular = s.wrist_singular;
      copy.shoulder_singular = s.shoulder_singular;
      out.solutions.push_back(copy);
      for (int i = model.dof() - 1; i >= 0 && ++at[i] == values[i].size(); --i) at[i] = 0;
    }
  }
  return out;
}

}  // namespace kinegen
