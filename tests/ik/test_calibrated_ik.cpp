// Calibrated arms keep their closed form (docs/ik.md, "Calibrated arms"): the
// nominal structure's candidates polished on the calibrated chain give the
// same solutions as the exact method (the general 6R elimination on the
// calibrated chain) on every target, each within 1e-12 of the reach, and the
// exact method takes only the targets near a fold or a singular set. Simulated
// calibrations (errors of a few tenths of a millimetre and milliradian on every
// frame), a file of the test robots, and the real UR10 calibrated from its
// tracker data.
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_extra.hpp>
#include <cstdlib>
#include <map>
#include <random>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/nominal_structure.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "real_data.hpp"
#include "sample_count.hpp"
#include "ur10_series_a.hpp"

namespace {

using namespace kinegen;

// The arm of `file` with errors drawn on every frame: `length` (the file's
// unit) and `angle` (rad) standard deviations.
ChainModel simulated_calibration(const std::string& file, double length, double angle, std::uint64_t seed) {
  ChainModel model = load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/" + file);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  Eigen::VectorXd eps(error_parameter_count(model.dof()));
  for (int i = 0; i < eps.size(); ++i) eps[i] = normal(rng) * (is_rotation_parameter(i) ? angle : length);
  apply_errors(model, eps);
  return model;
}

// `fewer`: targets where the fast path has fewer solutions than the exact
// method (it lost some); `more`: where it has more (each checked on the
// target and distinct, so the elimination lost them: near-parallel axes make
// its eigenproblem nearly singular).
struct Agreement {
  int targets = 0, fewer = 0, more = 0, exact = 0;
  double worst_position = 0, worst_rotation = 0;  // reaches, rad (the numeric reference's FK)
  std::size_t solutions = 0;
  std::map<std::string, int> reasons;  // why the exact method took a target, and how often
};

// The targets per arm: `full`, or KINEGEN_CALIBRATED_IK_TARGETS where it is set
// (docs/benchmarks.md measures agreement on 10 000).
int targets_per_arm(int full) {
  const char* set = std::getenv("KINEGEN_CALIBRATED_IK_TARGETS");
  return set ? std::max(1, std::atoi(set)) : kinegen::testing::sample_count(full);
}

// The fast path (ClosedFormIk of the calibrated model) against the exact
// method on targets of random configurations.
Agreement compare_with_exact(const ChainModel& calibrated, int targets, std::uint64_t seed) {
  const auto fast = ClosedFormIk::derive(calibrated, nullptr);
  const auto exact = ClosedFormIk::derive_exact(calibrated, nullptr);
  EXPECT_TRUE(fast && exact && fast->calibrated());
  Agreement a;
  if (!fast || !exact) return a;
  const auto robot = numeric_robot(calibrated);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < targets; ++k) {
    const Eigen::Isometry3d target = numeric::fk(calibrated, random_configuration(calibrated, rng));
    const IkResult f = fast->solve(*robot, target, {});
    const IkResult e = exact->solve(*robot, target, {});
    ++a.targets;
    a.exact += !f.note.empty();
    if (!f.note.empty()) ++a.reasons[f.note.substr(0, f.note.find(':'))];
    a.fewer += f.solutions.size() < e.solutions.size();
    a.more += f.solutions.size() > e.solutions.size();
    a.solutions += f.solutions.size();
    for (const IkSolution& s : f.solutions) {
      const Eigen::Isometry3d reached = numeric::fk(calibrated, s.q);
      a.worst_position = std::max(a.worst_position, (reached.translation() - target.translation()).norm() / calibrated.reach());
      a.worst_rotation = std::max(a.worst_rotation, Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle());
    }
  }
  return a;
}

void expect_agreement(const Agreement& a, const char* arm) {
  EXPECT_EQ(a.fewer, 0) << arm << ": of " << a.targets << " targets";
  EXPECT_LE(a.more, a.targets / 100) << arm;
  // 1e-12 of the reach (the reference FK's own rounding is below 1e-14).
  EXPECT_LE(a.worst_position, 1e-12) << arm;
  EXPECT_LE(a.worst_rotation, 1e-12) << arm;
  EXPECT_LE(a.exact, a.targets / 5) << arm << ": the exact method took " << a.exact << " of " << a.targets;
  std::printf(
      "%s: %d targets, %.2f solutions each, %d by the exact method, %d with fewer and %d with more solutions than "
      "it, worst residual %.2e reach / %.2e rad\n",
      arm, a.targets, static_cast<double>(a.solutions) / a.targets, a.exact, a.fewer, a.more, a.worst_position, a.worst_rotation);
  for (const auto& [reason, count] : a.reasons) std::printf("  %5d: %s\n", count, reason.c_str());
}

TEST(CalibratedIk, NominalStructureOfACalibratedArm) {
  const ChainModel calibrated = simulated_calibration("robots/ta40.yaml", 0.3, 3e-4, 1);
  const NominalStructure s = nominal_structure(calibrated);
  EXPECT_TRUE(s.calibrated);
  EXPECT_EQ(s.structure, "spherical wrist");
  EXPECT_GT(s.distance, 1e-5);
  EXPECT_LT(s.distance, 1e-2);
  EXPECT_TRUE(find_spherical_wrist(s.model, nullptr).has_value());
  EXPECT_FALSE(find_spherical_wrist(calibrated, nullptr).has_value());
  // The chain the closed form starts from keeps the errors that keep the structure
  // (the base's, the tool's, lengths...): nearer the arm than the file's nominal chain.
  EXPECT_LT(s.distance, 0.7 * s.nominal_distance);
  EXPECT_NEAR(s.nominal_distance, pose_distance(calibrated, without_errors(calibrated)), 1e-15);
  std::printf("ta40, 0.3 mm / 0.3 mrad: %.3g from the fitted structure, %.3g from the nominal chain\n", s.distance,
              s.nominal_distance);
  // A nominal file, and errors that keep the structure (the base's alone), stay as they are.
  EXPECT_FALSE(nominal_structure(load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml")).calibrated);
  ChainModel base_only = load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml");
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(error_parameter_count(6));
  eps.head<6>() << 1, -2, 0.5, 1e-3, 2e-3, -1e-3;
  apply_errors(base_only, eps);
  EXPECT_FALSE(nominal_structure(base_only).calibrated);
  // without_errors undoes apply_errors.
  const ChainModel nominal = without_errors(calibrated);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1, 1);
  const ChainModel file = load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml");
  EXPECT_LT((numeric::fk(nominal, q).matrix() - numeric::fk(file, q).matrix()).norm(), 1e-9);
}

TEST(CalibratedIk, SimulatedTa40AgreesWithTheExactMethod) {
  for (std::uint64_t seed : {1, 2}) {
    const ChainModel calibrated = simulated_calibration("robots/ta40.yaml", 0.3, 3e-4, seed);
    expect_agreement(compare_with_exact(calibrated, targets_per_arm(1500), 10 + seed), "ta40");
  }
}

TEST(CalibratedIk, SimulatedUr5AgreesWithTheExactMethod) {
  for (std::uint64_t seed : {1, 2}) {
    // The UR5's file is in metres: 0.3 mm and 0.3 mrad.
    const ChainModel calibrated = simulated_calibration("robots/ur5.yaml", 3e-4, 3e-4, seed);
    expect_agreement(compare_with_exact(calibrated, targets_per_arm(1500), 20 + seed), "ur5");
  }
}

// The real UR10 (IPA Series A, development data) calibrated from its tracker
// data, as docs/calibration.md does: its geometric errors folded into the arm.
TEST(CalibratedIk, RealUr10AgreesWithTheExactMethod) {
  const auto d = kinegen::testing::ur10_series_a("ipa_ur10_position.yaml");
  KINEGEN_REQUIRE_REAL_DATA(d, "../shared/data/realdata");
  const SeriesCalibration c = calibrate_with_sensor_frames(*d->robot, {d->fit}, {});
  ChainModel calibrated = d->robot->model();
  apply_errors(calibrated, c.arm.errors);
  const NominalStructure s = nominal_structure(calibrated);
  ASSERT_TRUE(s.calibrated);
  EXPECT_EQ(s.structure, "three parallel axes");
  expect_agreement(compare_with_exact(calibrated, targets_per_arm(1500), 31), "real ur10");
}

// The calibrated TA-40 of the test robots (errors of a simulated campaign
// with the default sizes: 1 mm and 0.15 degree) compiled in: its generated
// ik() against the exact method.
TEST(CalibratedIk, GeneratedTa40CalibratedAgreesWithTheExactMethod) {
  using G = kinegen::generated::Ta40Calibrated;
  static_assert(G::kAnalyticIk && G::kMaxIkSolutions == 16);
  const ChainModel model = load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/ta40_calibrated.yaml");
  const auto exact = ClosedFormIk::derive_exact(model, nullptr);
  ASSERT_TRUE(exact);
  EXPECT_EQ(exact->method().name, "general 6R");
  const auto robot = numeric_robot(model);
  std::mt19937_64 rng(41);
  int fewer = 0, more = 0, by_exact = 0;
  std::map<std::string, int> reasons;
  const int targets = targets_per_arm(1500);
  for (int k = 0; k < targets; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Isometry3d target = numeric::fk(model, q);
    const auto found = G::ik(to_pose(target));
    ASSERT_EQ(found.failure, nullptr);
    by_exact += found.exact_reason != nullptr;
    if (found.exact_reason) ++reasons[found.exact_reason];
    const int reference = static_cast<int>(exact->solve(*robot, target, {}).solutions.size());
    fewer += found.count < reference;
    more += found.count > reference;
    for (const auto& s : found) {
      EXPECT_LE(s.position_residual, 1e-12 * G::kReach);
      EXPECT_LE(s.rotation_residual, 1e-12);
      EXPECT_LE((numeric::fk(model, s.q).translation() - target.translation()).norm(), 1e-12 * G::kReach);
    }
  }
  EXPECT_EQ(fewer, 0);
  EXPECT_LE(more, targets / 100);
  // Its errors are large (1 mm and 2.6 mrad per frame: 0.019 of the reach and rad
  // from its nominal chain): a third of the targets lie near a fold or a singular set.
  EXPECT_LE(by_exact, targets / 2);
  std::printf("generated ta40_calibrated: %d targets, %d by the exact method, %d with more solutions than it\n", targets,
              by_exact, more);
  for (const auto& [reason, count] : reasons) std::printf("  %5d: %s\n", count, reason.c_str());
}

// solve_ik and kinegen's callers see the same path: the run-time result names
// the structure, and a target near the wrist singularity says why the exact
// method solved it.
TEST(CalibratedIk, SolveIkTakesTheFastPathAndSaysWhenItDoesNot) {
  const ChainModel calibrated = simulated_calibration("robots/ta40.yaml", 0.3, 3e-4, 3);
  const auto robot = numeric_robot(calibrated);
  Eigen::VectorXd q(6);
  q << 0.3, -0.4, 0.8, 0.5, 0.9, -0.2;
  IkResult r = solve_ik(*robot, numeric::fk(calibrated, q), {});
  EXPECT_EQ(r.method, IkSolveMethod::Analytic);
  EXPECT_EQ(r.structure, "spherical wrist");
  EXPECT_TRUE(r.note.empty()) << r.note;
  q[4] = 1e-3;  // joint 5 near 0: the wrist singularity
  r = solve_ik(*robot, numeric::fk(calibrated, q), {});
  EXPECT_NE(r.note.find("singular set"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("general 6R"), std::string::npos) << r.note;
  bool found = false;
  for (const IkSolution& s : r.solutions) found = found || (s.q - q).cwiseAbs().maxCoeff() < 1e-6;
  EXPECT_TRUE(found);
}

}  // namespace
