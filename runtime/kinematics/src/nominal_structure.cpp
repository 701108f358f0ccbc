#include "kinegen/kinematics/nominal_structure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

double pose_distance(const ChainModel& a, const ChainModel& b, int samples) {
  std::mt19937_64 rng(20261224);
  const double reach = a.reach() > 0 ? a.reach() : 1.0;
  double largest = 0;
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = random_configuration(a, rng);
    const Eigen::Isometry3d pa = numeric::fk(a, q), pb = numeric::fk(b, q);
    const double position = (pa.translation() - pb.translation()).norm() / reach;
    const double rotation = Eigen::AngleAxisd(pa.linear() * pb.linear().transpose()).angle();
    largest = std::max({largest, position, rotation});
  }
  return largest;
}

NominalStructure nominal_structure(const ChainModel& arm) {
  NominalStructure s;
  s.model = arm;
  if (arm.dof() != 6 || arm.errors.size() == 0) return s;
  ChainModel nominal = without_errors(arm);
  const std::optional<ClosedFormStructure> own = find_closed_form(arm, nullptr);
  const std::optional<ClosedFormStructure> structure = find_closed_form(nominal, nullptr);
  using Kind = ClosedFormStructure::Kind;
  if (!structure || structure->kind == Kind::General6R) return s;  // nothing more specific than the arm's own
  if (own && own->kind != Kind::General6R) return s;               // the calibration kept a structure
  s.distance = pose_distance(arm, nominal);
  s.structure = structure->name;
  s.model = std::move(nominal);
  s.calibrated = true;
  return s;
}

}  // namespace kinegen
