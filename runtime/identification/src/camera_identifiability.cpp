#include "kinegen/identification/camera_identifiability.hpp"

#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/free_frames.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

Eigen::MatrixXd camera_identification_rows(const ChainModel& model, const Eigen::VectorXd& q) {
  const int n = model.dof(), e = error_parameter_count(n);
  const double reach = model.reach();
  Eigen::MatrixXd j = numeric::error_jacobian(model, q);
  j.bottomRows(3) *= reach;
  for (int c = 0; c < e; ++c) {
    if (is_rotation_parameter(c)) j.col(c) /= reach;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(9, e + 12);
  A.topLeftCorner(6, e) = j;
  A.block(6, 0, 3, e) = j.topRows(3);
  A.block(0, e, 6, 6) = j.leftCols(6);
  A.block(6, e, 3, 6) = j.topRows(3).leftCols(6);
  A.block(0, e + 6, 6, 6) = j.middleCols(kErrorsPerFrame * n, 6);
  return A;
}

namespace {

// With touches: camera-pose rows (the target's and the mount's motions free)
// and tool-point rows (the target's motion free, the mount's not); an arm
// column is kept when it raises the rank of those nuisance columns and the
// columns kept before it.
void eliminate_with_touches(const ChainModel& model, IdentifiabilityReport& report) {
  const int n = model.dof(), configurations = 40;
  std::mt19937_64 rng(7);
  Eigen::MatrixXd A(9 * configurations, error_parameter_count(n) + 12);
  for (int k = 0; k < configurations; ++k)
    A.middleRows(9 * k, 9) = camera_identification_rows(model, random_configuration(model, rng));
  Eigen::MatrixXd basis = A.rightCols(12);
  std::vector<int> kept;
  for (int c : report.kept) {
    ErrorParameter& p = report.parameters[c];
    Eigen::MatrixXd grown(basis.rows(), basis.cols() + 1);
    grown << basis, A.col(c);
    if (error_frame(c) == 0 || linalg::numeric_rank(grown, 1e-9) <= basis.cols()) {
      p.kept = false;
      p.rule = error_frame(c) == n ? "camera-mount" : "camera-target";
      p.explanation = error_frame(c) == 0   ? "the base error E_0 is absorbed by the target's unknown pose"
                      : error_frame(c) == n ? "the camera mount absorbs what the touches do not show of the last frame"
                                            : "a motion of the target or of the camera mount has the same effect";
      continue;
    }
    basis = grown;
    kept.push_back(c);
  }
  report.kept = kept;
}

}  // namespace

IdentifiabilityReport analyze_camera_identifiability(const ChainModel& model, bool touches, const ParameterChoice& choice) {
  IdentifiabilityReport report = analyze_identifiability(model, Measurement::Pose);
  apply_choice(model, report, choice);
  if (touches) {
    eliminate_with_touches(model, report);
    return report;
  }
  kept_with_free_frames(model, report,
                        {{0, "camera-target", "the base error E_0 is absorbed by the target's unknown pose"},
                         {model.dof(), "camera-mount", "the last frame's error is absorbed by the unknown camera mount"}},
                        "a motion of the target or of the camera mount has the same effect");
  return report;
}

}  // namespace kinegen
