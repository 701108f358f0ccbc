#include "kinegen/ik/check_ik.hpp"

#include <random>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "solution_tools.hpp"

namespace kinegen {

namespace {

bool contains(const ChainModel& model, const std::vector<IkSolution>& solutions, const Eigen::VectorXd& q) {
  return !ik_detail::distinct_from(solutions, q, model.dof(), [&](int i) { return model.joints[i].type; });
}

}  // namespace

FunctionAgreement check_ik(const Robot& generated, int samples, std::uint64_t seed) {
  const ChainModel& model = generated.model();
  FunctionAgreement f{"ik"};
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dof());
  std::string why;
  const auto runtime = ClosedFormIk::derive(model, &why);
  if (!generated.analytic_ik(generated.fk(zero), zero, 1e-10) || !runtime) {
    f.note = generated.analytic_ik_method().empty() ? "no generated closed form" : "no run-time closed form: " + why;
    f.pass = true;
    return f;
  }
  const std::unique_ptr<Robot> reference = numeric_robot(model);
  // A calibrated arm: its exact method too (the general 6R elimination on the calibrated chain).
  const std::optional<ClosedFormIk> exact = runtime->calibrated() ? ClosedFormIk::derive_exact(model, nullptr) : std::nullopt;
  if (exact) f.exact_mismatches = 0;
  std::mt19937_64 rng(seed ^ 0x1c);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Isometry3d target = generated.fk(q);
    std::string exact_reason;
    const std::vector<IkSolution> solutions =
        generated.analytic_ik(target, q, 1e-10, &exact_reason).value_or(std::vector<IkSolution>{});
    if (!exact_reason.empty()) ++f.exact_solved;
    if (exact && exact->solve(*reference, target, {}).solutions.size() != solutions.size()) ++f.exact_mismatches;
    for (const IkSolution& s : solutions) {
      const Eigen::Isometry3d reached = generated.fk(s.q);
      f.max_abs_length = std::max(f.max_abs_length, (reached.translation() - target.translation()).norm());
      f.max_abs_unitless = std::max(f.max_abs_unitless, Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle());
    }
    if (!contains(model, solutions, q)) ++f.missed;
    const IkResult other = runtime->solve(*reference, target, {});
    if (other.solutions.size() != solutions.size()) ++f.mismatches;
  }
  f.max_rel_length = f.max_abs_length / model.reach();
  f.pass = f.max_rel_length <= 1e-9 && f.max_abs_unitless <= 1e-9 && f.missed == 0 && f.mismatches <= samples / 100 &&
           f.exact_mismatches <= samples / 100;
  return f;
}

}  // namespace kinegen
