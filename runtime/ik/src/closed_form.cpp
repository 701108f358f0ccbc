#include "kinegen/ik/closed_form.hpp"


#include "kinegen/core/chain_views.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "solution_tools.hpp"

namespace kinegen {

using closed_form::AxisChain;
using closed_form::Candidate;

struct ClosedFormIk::Plan {
  IkMethod method;
  bool reversed = false;        // the solver works on reversed_chain(model)
  ChainModel solved_model;      // the model (or its reversal) the solver derived from
  std::unique_ptr<Robot> solved_robot;  // its numeric robot, for the spherical-wrist solver's own checks
  std::optional<SphericalWristIk> wrist;
  std::optional<closed_form::ParallelAxes> parallel;
  std::optional<closed_form::General6R> general;
};

namespace {

Eigen::VectorXd reversed_order(const Eigen::VectorXd& q) { return q.reverse(); }

}  // namespace

std::optional<ClosedFormIk> ClosedFormIk::derive(const ChainModel& model, std::string* why_not) {
  std::optional<ClosedFormStructure> found = find_closed_form(model, why_not);
  if (!found) return std::nullopt;
  auto plan = std::make_shared<Plan>();
  plan->method = IkMethod{found->name, found->detail, found->passed, found->max_solutions, found->kind};
  plan->reversed = found->reversed;
  plan->solved_model = found->reversed ? reversed_chain(model) : model;
  plan->solved_robot = numeric_robot(plan->solved_model);
  if (found->wrist) plan->wrist = SphericalWristIk::derive(plan->solved_model, nullptr);
  plan->parallel = std::move(found->parallel);
  plan->general = std::move(found->general);
  ClosedFormIk ik;
  ik.plan_ = std::move(plan);
  return ik;
}

const IkMethod& ClosedFormIk::method() const { return plan_->method; }

IkResult ClosedFormIk::solve(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) const {
  const Plan& plan = *plan_;
  IkResult result;
  result.method = IkSolveMethod::Analytic;
  result.code = IkCode::Runtime;
  result.structure = plan.method.name;
  const Eigen::Isometry3d solved_target = plan.reversed ? Eigen::Isometry3d(target.inverse()) : target;
  Eigen::VectorXd current = options.current.value_or(Eigen::VectorXd::Zero(6));
  if (plan.reversed) current = reversed_order(current);
  auto back = [&](const Eigen::VectorXd& q) { return plan.reversed ? reversed_order(q) : q; };
  if (plan.wrist && !plan.reversed) {
    result = plan.wrist->solve(robot, target, options);
    result.structure = plan.method.name;
    return result;
  }
  if (plan.wrist) {
    IkOptions solved = options;
    solved.current = current;
    for (const IkSolution& s : plan.wrist->solve(*plan.solved_robot, solved_target, solved).solutions) {
      ik_tools::accept_candidate(robot, target, options, back(s.q), s.wrist_singular, s.shoulder_singular, result);
    }
  } else {
    std::vector<Candidate> candidates;
    auto add = [&](const Candidate& k) { candidates.push_back(k); };
    const AxisChain& chain = plan.parallel ? plan.parallel->chain : plan.general->chain;
    if (plan.parallel) {
      closed_form::parallel_axes_solve(*plan.parallel, solved_target, chain.angles(current), add);
    } else {
      const char* why = "";
      const auto right = closed_form::general_6r_right(chain, solved_target);
      if (!closed_form::general_6r_solve(*plan.general, right, solved_target, add, &why)) {
        IkResult numeric = numeric_ik(robot, target, options);
        numeric.note = std::string(why) + ": numeric search";
        return numeric;
      }
    }
    const int steps = plan.general ? 8 : 4;
    for (const Candidate& k : candidates) {
      Eigen::VectorXd q(6);
      for (int i = 0; i < 6; ++i) q[i] = chain.sign[i] * k.angle(i) - chain.offset[i];
      ik_tools::accept_candidate(robot, target, options, back(q), k.wrist_singular, k.shoulder_singular, result, steps);
    }
  }
  result.reachable = !result.solutions.empty();
  return result;
}

}  // namespace kinegen
