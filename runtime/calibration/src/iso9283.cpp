#include "kinegen/calibration/iso9283.hpp"

#include <algorithm>
#include <cmath>

#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

std::vector<RepeatedPose> iso9283_repeated_poses(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m,
                                                 double tolerance, const JointTerms& terms) {
  std::vector<RepeatedPose> groups;
  for (std::size_t k = 0; k < m.size(); ++k) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const RepeatedPose& g) { return (g.q - m.q[k]).cwiseAbs().maxCoeff() <= tolerance; });
    if (it == groups.end()) {
      groups.push_back({m.q[k], {k}});
    } else {
      it->rows.push_back(k);
    }
  }
  std::vector<RepeatedPose> repeated;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(eps.size());
  for (RepeatedPose& g : groups) {
    if (g.rows.size() < 2) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::size_t k : g.rows) centre += m.position[k];
    centre /= static_cast<double>(g.rows.size());
    g.accuracy_nominal = (centre - robot.fk_errors(g.q, zero).translation()).norm();
    g.accuracy_calibrated = (centre - robot.fk_errors(joints_with_terms(robot, terms, g.q), eps).translation()).norm();
    std::vector<double> l;
    for (std::size_t k : g.rows) l.push_back((m.position[k] - centre).norm());
    double mean = 0, spread = 0;
    for (double v : l) mean += v / l.size();
    for (double v : l) spread += (v - mean) * (v - mean) / (l.size() - 1);
    g.repeatability = mean + 3 * std::sqrt(spread);
    repeated.push_back(g);
  }
  return repeated;
}

}  // namespace kinegen
