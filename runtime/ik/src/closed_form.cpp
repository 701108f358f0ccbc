#include "kinegen/ik/closed_form.hpp"

#include "kinegen/codegen/calibrated_ik.hpp"
#include "kinegen/core/chain_views.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/kinematics/nominal_structure.hpp"
#include "solution_tools.hpp"

namespace kinegen {

using closed_form::AxisChain;
using closed_form::Candidate;

struct ClosedFormIk::Plan {
  IkMethod method;
  bool reversed = false;    // the solver works on reversed_chain(structure)
  ChainModel solved_model;  // the structure's model (or its reversal) the solver derived from
  std::optional<SphericalWristIk> wrist;
  std::optional<closed_form::ParallelAxes> parallel;
  std::optional<closed_form::General6R> general;
  // The arm whose chain every candidate is checked and polished on (the
  // structure's own, or a calibrated arm of a nominal structure).
  ChainModel arm;
  polish::Chain chain;
  bool calibrated = false;
  double distance = 0;                        // the calibrated arm's from its nominal chain
  std::shared_ptr<const ClosedFormIk> exact;  // calibrated: the general 6R elimination on the arm itself
};

std::optional<ClosedFormIk> ClosedFormIk::derive_on(const ChainModel& arm, const ChainModel& structure, std::string* why_not) {
  std::optional<ClosedFormStructure> found = find_closed_form(structure, why_not);
  if (!found) return std::nullopt;
  auto plan = std::make_shared<Plan>();
  plan->method = IkMethod{found->name, found->detail, found->passed, found->max_solutions, found->kind};
  plan->reversed = found->reversed;
  plan->solved_model = found->reversed ? reversed_chain(structure) : structure;
  if (found->wrist) plan->wrist = SphericalWristIk::derive(plan->solved_model, nullptr);
  plan->parallel = std::move(found->parallel);
  plan->general = std::move(found->general);
  plan->arm = arm;
  plan->chain = polish_chain(arm);
  ClosedFormIk ik;
  ik.plan_ = std::move(plan);
  return ik;
}

std::optional<ClosedFormIk> ClosedFormIk::derive(const ChainModel& model, std::string* why_not) {
  const NominalStructure nominal = nominal_structure(model);
  std::optional<ClosedFormIk> ik = derive_on(model, nominal.model, why_not);
  if (!ik || !nominal.calibrated) return ik;
  auto plan = std::const_pointer_cast<Plan>(ik->plan_);
  plan->calibrated = true;
  plan->distance = nominal.distance;
  plan->method.max_solutions = 16;
  plan->method.detail += " (the nominal structure of a calibrated arm: its candidates polished on the calibrated chain)";
  if (auto exact = derive_exact(model, nullptr)) plan->exact = std::make_shared<const ClosedFormIk>(std::move(*exact));
  return ik;
}

std::optional<ClosedFormIk> ClosedFormIk::derive_exact(const ChainModel& model, std::string* why_not) {
  return derive_on(model, model, why_not);
}

const IkMethod& ClosedFormIk::method() const { return plan_->method; }
bool ClosedFormIk::calibrated() const { return plan_->calibrated; }

bool ClosedFormIk::candidates(const Eigen::Isometry3d& target, const IkOptions& options, ik_tools::Candidates& c,
                              const char** why_not) const {
  const Plan& plan = *plan_;
  const Eigen::Isometry3d solved_target = plan.reversed ? Eigen::Isometry3d(target.inverse()) : target;
  Eigen::VectorXd current = options.current.value_or(Eigen::VectorXd::Zero(6));
  if (plan.reversed) current = Eigen::VectorXd(current.reverse());
  if (plan.wrist && !plan.reversed) {
    plan.wrist->candidates(target, options, c);
  } else if (plan.wrist) {
    IkOptions solved = options;
    solved.current = current;
    ik_tools::Candidates reversed;
    plan.wrist->candidates(solved_target, solved, reversed);
    for (int k = 0; k < reversed.count; ++k) {
      double y[6], x[6];
      for (int j = 0; j < 6; ++j) y[j] = reversed.p.y[5 - j][k], x[j] = reversed.p.x[5 - j][k];
      c.add(y, x, reversed.wrist_singular[k], reversed.shoulder_singular[k]);
    }
    c.margins = reversed.margins;
  } else {
    const AxisChain& chain = plan.parallel ? plan.parallel->chain : plan.general->chain;
    auto add = [&](const Candidate& k) { closed_form::add_candidate(chain, k, plan.reversed, c); };
    if (plan.parallel) {
      closed_form::parallel_axes_solve(*plan.parallel, solved_target, chain.angles(current), add, &c.margins);
    } else if (!closed_form::general_6r_solve(*plan.general, closed_form::general_6r_right(chain, solved_target), solved_target,
                                              add, why_not)) {
      return false;
    }
  }
  return true;
}

IkResult ClosedFormIk::solve(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) const {
  const Plan& plan = *plan_;
  ik_tools::Candidates c;
  const char* why = "";
  if (!candidates(target, options, c, &why)) {
    IkResult numeric = numeric_ik(robot, target, options);
    numeric.note = std::string(why) + ": numeric search";
    return numeric;
  }
  IkResult result;
  result.method = IkSolveMethod::Analytic;
  result.code = IkCode::Runtime;
  result.structure = plan.method.name;
  if (plan.calibrated) {
    const char* reason = ik_detail::near_decision(c.margins, plan.distance);
    ik_tools::finish_candidates(plan.arm, plan.chain, c, target, ik_detail::kCalibratedTolerance, ik_detail::kCalibratedSteps,
                                result);
    if (!reason) reason = ik_detail::polished_verdict(c, static_cast<int>(result.solutions.size()));
    if (reason) return solve_exactly(robot, target, options, reason, c);
  } else {
    const int steps = options.tolerance < 1e-11 ? ik_detail::kExactSteps : plan.general ? 8 : 4;
    ik_tools::finish_candidates(plan.arm, plan.chain, c, target, options.tolerance, steps, result);
  }
  result.reachable = !result.solutions.empty();
  return result;
}

IkResult ClosedFormIk::solve_exactly(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options,
                                     const char* reason, const ik_tools::Candidates& polished) const {
  IkOptions tight = options;
  tight.tolerance = ik_detail::kCalibratedTolerance;
  IkResult result = plan_->exact ? plan_->exact->solve(robot, target, tight) : numeric_ik(robot, target, tight);
  // The nominal candidates that converged, where the elimination lost them (codegen/calibrated_ik.hpp).
  if (result.method == IkSolveMethod::Analytic) ik_tools::merge_candidates(plan_->arm, polished, result);
  const std::string method = plan_->exact ? "the general 6R elimination on the calibrated chain" : "the numeric search";
  result.note = std::string(reason) + ": solved by " + method + (result.note.empty() ? "" : " (" + result.note + ")");
  return result;
}

}  // namespace kinegen
