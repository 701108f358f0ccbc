#include "kinegen/calibration/campaign.hpp"

#include "kinegen/kinematics/joint_terms.hpp"

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"

namespace kinegen {

Eigen::VectorXd draw_errors(const ChainModel& model, double translation_sigma, double rotation_sigma,
                            std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd e(error_parameter_count(model.dof()));
  for (int i = 0; i < e.size(); ++i) e[i] = n(rng) * (is_rotation_parameter(i) ? rotation_sigma : translation_sigma);
  return e;
}

Measurements simulate_measurements(const Robot& robot, const Eigen::VectorXd& truth,
                                   const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options,
                                   std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  const double reach = robot.model().reach();
  Measurements m;
  m.kind = options.kind;
  for (const auto& q : configurations) {
    const Eigen::Isometry3d T = robot.fk_errors(effective_joints(robot.model(), options.terms, q), truth);
    Eigen::Vector3d p = T.translation() + options.noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    if (options.outlier_fraction > 0 && u(rng) < options.outlier_fraction) {
      p += options.outlier_size * Eigen::Vector3d(n(rng), n(rng), n(rng));
    }
    m.q.push_back(q);
    m.position.push_back(p);
    if (options.kind == Measurement::Pose) {
      const Eigen::Vector3d noise = options.noise / reach * Eigen::Vector3d(n(rng), n(rng), n(rng));
      m.rotation.push_back(so3::log(so3::exp(noise) * T.linear()));
    }
  }
  return m;
}

}  // namespace kinegen
