#include "kinegen/check.hpp"

#include <algorithm>

#include "kinegen/numeric_reference.hpp"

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
  FunctionAgreement fk{"fk"}, jacobian{"jacobian"}, frames{"frames"};
  std::mt19937_64 rng(seed);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    compare_pose(generated.fk(q), numeric::fk(model, q), fk);
    const Eigen::MatrixXd dJ = generated.jacobian(q) - numeric::jacobian(model, q);
    jacobian.max_abs_length = std::max(jacobian.max_abs_length, dJ.topRows(3).cwiseAbs().maxCoeff());
    jacobian.max_abs_unitless = std::max(jacobian.max_abs_unitless, dJ.bottomRows(3).cwiseAbs().maxCoeff());
    const auto g = generated.frames(q);
    const auto n = numeric::frames(model, q);
    for (std::size_t i = 0; i < g.size(); ++i) compare_pose(g[i], n[i], frames);
  }
  report.pass = true;
  for (FunctionAgreement* f : {&fk, &jacobian, &frames}) {
    f->max_rel_length = f->max_abs_length / report.reach;
    f->pass = f->max_rel_length <= tolerance && f->max_abs_unitless <= tolerance;
    report.pass = report.pass && f->pass;
    report.functions.push_back(*f);
  }
  return report;
}

}  // namespace kinegen
