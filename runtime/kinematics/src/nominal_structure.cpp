#include "kinegen/kinematics/nominal_structure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "kinegen/core/error_model.hpp"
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

namespace {

// Whether `chain` has the closed form `nominal` found on the nominal chain, with
// the same methods: a spherical wrist's decoupled shoulder stays decoupled (the
// generator's choice), and a rank-deficient shoulder stays rank-deficient (the
// run-time reduction: a nearly singular one would make its equation ill-conditioned).
bool keeps_structure(const ChainModel& chain, const ClosedFormStructure& nominal) {
  const std::optional<ClosedFormStructure> s = find_closed_form(chain, nullptr);
  if (!s || s->kind != nominal.kind || s->reversed != nominal.reversed) return false;
  if (!nominal.wrist) return true;
  const double reach = chain.reach();
  return s->wrist && s->wrist->full_rank == nominal.wrist->full_rank &&
         decoupled_shoulder(*s->wrist, reach) == decoupled_shoulder(*nominal.wrist, reach);
}

// The nominal chain with every error parameter of the calibration that keeps
// its structure (one at a time, in the error vector's order, each checked with
// those kept before it): the base's and the tool's errors, lengths along the
// axes, rotations about them... Only the parameters that break the structure
// (the wrist axes' miss, the parallel axes' tilt) are left out, so the closed
// form starts from a chain as near the calibrated arm as the structure allows.
ChainModel fitted_structure(const ChainModel& arm, const ChainModel& nominal, const ClosedFormStructure& structure) {
  Eigen::VectorXd kept = Eigen::VectorXd::Zero(arm.errors.size());
  ChainModel fitted = nominal;
  for (int i = 0; i < arm.errors.size(); ++i) {
    if (arm.errors[i] == 0) continue;
    Eigen::VectorXd trial = kept;
    trial[i] = arm.errors[i];
    ChainModel chain = nominal;
    apply_errors(chain, trial);
    chain.errors.resize(0);
    if (keeps_structure(chain, structure)) kept = trial, fitted = std::move(chain);
  }
  return fitted;
}

}  // namespace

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
  ChainModel fitted = fitted_structure(arm, nominal, *structure);
  s.nominal_distance = pose_distance(arm, nominal);
  s.distance = pose_distance(arm, fitted);
  s.structure = structure->name;
  s.model = std::move(fitted);
  s.calibrated = true;
  return s;
}

}  // namespace kinegen
