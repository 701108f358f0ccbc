#include "kinegen/kinematics/check.hpp"

#include <algorithm>

#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {
void compare_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, FunctionAgreement& f) {
  f.max_abs_length = std::max(f.max_abs_length, (a.translation() - b.translation()).cwiseAbs().maxCoeff());
  f.max_abs_unitless = std::max(f.max_abs_unitless, (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}
}  // namespace

CheckReport check_against_reference(const Robot& generated, int samples, std::uint64_t seed, double tolerance) {
  const ChainModel& model = generated.model();
  CheckReport report;
  report.robot = model.name;
  report.samples = samples;
  report.seed = seed;
  report.reach = model.reach();
  report.tolerance = tolerance;
  FunctionAgreement fk{"fk"}, jacobian{"jacobian"}, frames{"frames"}, error_jacobian{"error_jacobian"},
      error_fd{"error_jacobian_fd"};
  const int parameters = error_parameter_count(model.dof());
  // The reference applies a calibrated file's joint terms as the run time does (joint_terms.hpp).
  const std::unique_ptr<Robot> reference = with_joint_terms(numeric_robot(model), model.joint_terms);
  const int fd_samples = std::max(1, samples / 20);  // 2 * 6(n+1) fk_errors per sample
  std::mt19937_64 rng(seed);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    compare_pose(generated.fk(q), reference->fk(q), fk);
    const Eigen::MatrixXd dJ = generated.jacobian(q) - reference->jacobian(q);
    jacobian.max_abs_length = std::max(jacobian.max_abs_length, dJ.topRows(3).cwiseAbs().maxCoeff());
    jacobian.max_abs_unitless = std::max(jacobian.max_abs_unitless, dJ.bottomRows(3).cwiseAbs().maxCoeff());
    const auto g = generated.frames(q);
    const auto n = reference->frames(q);
    for (std::size_t i = 0; i < g.size(); ++i) compare_pose(g[i], n[i], frames);
    const Eigen::MatrixXd Je = generated.error_jacobian(q);
    const Eigen::MatrixXd dJe = Je - reference->error_jacobian(q);
    error_jacobian.max_abs_length = std::max(error_jacobian.max_abs_length, dJe.topRows(3).cwiseAbs().maxCoeff());
    error_jacobian.max_abs_unitless = std::max(error_jacobian.max_abs_unitless, dJe.bottomRows(3).cwiseAbs().maxCoeff());
    if (k < fd_samples) {
      const double h = 1e-6;
      for (int p = 0; p < parameters; ++p) {
        Eigen::VectorXd plus = Eigen::VectorXd::Zero(parameters), minus = plus;
        const bool rotation = is_rotation_parameter(p);
        const double step = rotation ? h : h * report.reach;
        plus[p] = step;
        minus[p] = -step;
        const Eigen::Isometry3d a = generated.fk_errors(q, plus), b = generated.fk_errors(q, minus);
        const Eigen::Vector3d dp = (a.translation() - b.translation()) / (2 * step);
        const Eigen::Matrix3d W = (a.linear() - b.linear()) / (2 * step) * generated.fk(q).linear().transpose();
        const Eigen::Vector3d dw(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
        // Rotation columns are length per radian: compare them relative to the reach.
        const double column_scale = rotation ? report.reach : 1.0;
        error_fd.max_abs_length =
            std::max(error_fd.max_abs_length, (Je.col(p).head<3>() - dp).cwiseAbs().maxCoeff() / column_scale * report.reach);
        error_fd.max_abs_unitless = std::max(
            error_fd.max_abs_unitless, (Je.col(p).tail<3>() - dw / 2).cwiseAbs().maxCoeff() * (rotation ? 1.0 : report.reach));
      }
    }
  }
  report.pass = true;
  for (FunctionAgreement* f : {&fk, &jacobian, &frames, &error_jacobian, &error_fd}) {
    f->max_rel_length = f->max_abs_length / report.reach;
    const double limit = f == &error_fd ? 1e-6 : tolerance;
    f->pass = f->max_rel_length <= limit && f->max_abs_unitless <= limit;
    report.pass = report.pass && f->pass;
    report.functions.push_back(*f);
  }
  return report;
}

}  // namespace kinegen
