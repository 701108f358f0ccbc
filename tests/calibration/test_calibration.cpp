// Calibration on simulated arms whose true errors are hidden from the solver.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <filesystem>
#include <fstream>

#include "kinegen/registry/registry.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/iso9283.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

using kinegen::Measurement;

struct Campaign {
  std::unique_ptr<kinegen::Robot> robot;
  Eigen::VectorXd truth;
};

Campaign campaign(const std::string& name, std::uint64_t seed, bool kept_only, Measurement kind) {
  Campaign c{kinegen::load_robot(name), {}};
  const auto& model = c.robot->model();
  std::mt19937_64 rng(seed);
  c.truth = kinegen::draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  if (kept_only) {
    const auto report = kinegen::analyze_identifiability(model, kind);
    Eigen::VectorXd only = Eigen::VectorXd::Zero(c.truth.size());
    for (int k : report.kept) only[k] = c.truth[k];
    c.truth = only;
  }
  return c;
}

std::vector<Eigen::VectorXd> random_poses(const kinegen::ChainModel& model, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < n; ++k) qs.push_back(kinegen::random_configuration(model, rng));
  return qs;
}

kinegen::Measurements measure(const Campaign& c, const std::vector<Eigen::VectorXd>& qs, Measurement kind, double noise,
                              std::uint64_t seed, double outliers = 0, double outlier_size = 0) {
  std::mt19937_64 rng(seed);
  kinegen::SimulationOptions o;
  o.kind = kind;
  o.noise = noise;
  o.outlier_fraction = outliers;
  o.outlier_size = outlier_size;
  return kinegen::simulate_measurements(*c.robot, c.truth, qs, o, rng);
}

// RMS distance between the calibrated model and the true arm on held-out poses.
double held_out_error(const Campaign& c, const Eigen::VectorXd& estimate, const std::vector<Eigen::VectorXd>& qs) {
  double sum = 0;
  for (const auto& q : qs) {
    sum += (c.robot->fk_errors(q, estimate).translation() - c.robot->fk_errors(q, c.truth).translation()).squaredNorm();
  }
  return std::sqrt(sum / qs.size());
}

// What the reported covariance predicts for that error: E|G (x - x*)|^2 = trace(G Sigma G^T).
double predicted_error(const Campaign& c, const kinegen::CalibrationResult& result, const std::vector<Eigen::VectorXd>& qs) {
  double sum = 0;
  for (const auto& q : qs) {
    const Eigen::MatrixXd J = kinegen::error_jacobian_at(*c.robot, q, result.errors).topRows(3);
    Eigen::MatrixXd G(3, result.identifiability.kept.size());
    for (std::size_t i = 0; i < result.identifiability.kept.size(); ++i) G.col(i) = J.col(result.identifiability.kept[i]);
    sum += (G * result.covariance * G.transpose()).trace();
  }
  return std::sqrt(sum / qs.size());
}

TEST(Calibration, NoiseFreeRecoversIdentifiableParametersExactly) {
  for (const auto& [name, kind] : std::vector<std::pair<std::string, Measurement>>{
           {"ta40", Measurement::Position}, {"puma560", Measurement::Pose}, {"stanford", Measurement::Position}}) {
    const Campaign c = campaign(name, 1, true, kind);
    const auto& model = c.robot->model();
    for (const auto method : {kinegen::CalibrationMethod::LevenbergMarquardt, kinegen::CalibrationMethod::Linear}) {
      kinegen::CalibrationOptions options;
      options.method = method;
      const auto result = kinegen::calibrate(*c.robot, measure(c, random_poses(model, 60, 2), kind, 0, 3), options);
      EXPECT_LE((result.errors - c.truth).norm(), 1e-8 * c.truth.norm()) << name;
      EXPECT_LE(held_out_error(c, result.errors, random_poses(model, 200, 4)), 1e-9 * model.reach()) << name;
    }
  }
}

TEST(Calibration, NoiseFreeWithErrorsInEveryParameterFitsTheTrueArm) {
  // Eliminated parameters carry errors too. The rules are exact at first order;
  // with finite errors (1 mm, 0.15 deg) what the 25 kept parameters cannot
  // absorb is second order (e.g. eps_x6, eps_y6 move the tool point off joint
  // 6's axis, so E5's rotations no longer act as pure translations): about a
  // micrometre, against millimetres before calibration.
  const Campaign c = campaign("ta40", 5, false, Measurement::Position);
  const auto qs = random_poses(c.robot->model(), 1000, 8);
  const auto result =
      kinegen::calibrate(*c.robot, measure(c, random_poses(c.robot->model(), 80, 6), Measurement::Position, 0, 7), {});
  const double nominal = held_out_error(c, Eigen::VectorXd::Zero(c.truth.size()), qs);
  const double calibrated = held_out_error(c, result.errors, qs);
  EXPECT_LT(calibrated, 5e-3) << calibrated;  // mm
  EXPECT_LT(calibrated, 1e-3 * nominal) << calibrated << " vs nominal " << nominal;
}

class NoisyTa40 : public ::testing::Test {
 protected:
  static constexpr double kNoise = 0.1;  // mm
  Campaign c = campaign("ta40", 11, false, Measurement::Position);
  const kinegen::ChainModel& model = c.robot->model();
  std::vector<Eigen::VectorXd> planned =
      kinegen::plan_poses(model, Measurement::Position, 100, kinegen::ObservabilityIndex::O1, 12);
  std::vector<Eigen::VectorXd> holdout = random_poses(model, 1000, 13);
};

TEST_F(NoisyTa40, HeldOutErrorMatchesCovarianceAndBeatsNominal) {
  const auto result = kinegen::calibrate(*c.robot, measure(c, planned, Measurement::Position, kNoise, 14), {});
  const double calibrated = held_out_error(c, result.errors, holdout);
  const double nominal = held_out_error(c, Eigen::VectorXd::Zero(c.truth.size()), holdout);
  const double predicted = predicted_error(c, result, holdout);
  EXPECT_LT(calibrated, 1.5 * predicted) << "calibrated " << calibrated << " predicted " << predicted;
  EXPECT_GT(calibrated, predicted / 1.5) << "calibrated " << calibrated << " predicted " << predicted;
  EXPECT_LT(20 * calibrated, nominal) << "calibrated " << calibrated << " nominal " << nominal;
  EXPECT_NEAR(result.sigma, kNoise, 0.2 * kNoise);
}

TEST_F(NoisyTa40, NormalizedEstimationErrorIsChiSquare) {
  // Truth in the kept parameters only, so their true values are known exactly.
  double nees = 0;
  int dof = 0;
  const int campaigns = 20;
  for (int k = 0; k < campaigns; ++k) {
    const Campaign kc = campaign("ta40", 100 + k, true, Measurement::Position);
    const auto r = kinegen::calibrate(*kc.robot, measure(kc, planned, Measurement::Position, kNoise, 200 + k), {});
    Eigen::VectorXd e(r.identifiability.kept.size());
    for (std::size_t i = 0; i < r.identifiability.kept.size(); ++i) {
      e[i] = r.errors[r.identifiability.kept[i]] - kc.truth[r.identifiability.kept[i]];
    }
    nees += e.dot(r.covariance.ldlt().solve(e));
    dof += static_cast<int>(e.size());
  }
  // Sum of 20 chi-square(25) draws: chi-square(500), 99.9 % interval about [404, 606].
  EXPECT_GT(nees, 404) << nees;
  EXPECT_LT(nees, 606) << nees;
  EXPECT_EQ(dof, 500);
}

TEST_F(NoisyTa40, HuberLossWithstandsOutliers) {
  const auto clean = kinegen::calibrate(*c.robot, measure(c, planned, Measurement::Position, kNoise, 15), {});
  const auto dirty_data = measure(c, planned, Measurement::Position, kNoise, 15, 0.05, 10.0);
  kinegen::CalibrationOptions huber;
  huber.loss = kinegen::RobustLoss::Huber;
  const auto robust = kinegen::calibrate(*c.robot, dirty_data, huber);
  const auto plain = kinegen::calibrate(*c.robot, dirty_data, {});
  const double e_clean = held_out_error(c, clean.errors, holdout);
  const double e_robust = held_out_error(c, robust.errors, holdout);
  const double e_plain = held_out_error(c, plain.errors, holdout);
  EXPECT_LT(e_robust, 1.5 * e_clean) << "robust " << e_robust << " clean " << e_clean;
  EXPECT_GT(e_plain, e_robust) << "plain " << e_plain << " robust " << e_robust;
}

TEST_F(NoisyTa40, PlannedPosesGiveLowerUncertaintyThanRandom) {
  const auto plan = kinegen::calibrate(*c.robot, measure(c, planned, Measurement::Position, kNoise, 16), {});
  const auto random = kinegen::calibrate(*c.robot, measure(c, random_poses(model, 100, 17), Measurement::Position, kNoise, 16), {});
  EXPECT_LT(plan.covariance.trace(), random.covariance.trace());
  const auto report = kinegen::analyze_identifiability(model, Measurement::Position);
  const auto o_plan = kinegen::observability(kinegen::scaled_identification_matrix(model, report, planned), 100);
  const auto o_random =
      kinegen::observability(kinegen::scaled_identification_matrix(model, report, random_poses(model, 100, 17)), 100);
  EXPECT_GT(o_plan.o1, o_random.o1);
}

TEST(Calibration, RejectsTooFewAndDegeneratePoses) {
  const Campaign c = campaign("ta40", 1, false, Measurement::Position);
  const auto qs = random_poses(c.robot->model(), 5, 1);
  EXPECT_THROW(kinegen::calibrate(*c.robot, measure(c, qs, Measurement::Position, 0.1, 1), {}), std::invalid_argument);
  const std::vector<Eigen::VectorXd> repeated(40, qs[0]);
  try {
    kinegen::calibrate(*c.robot, measure(c, repeated, Measurement::Position, 0.1, 1), {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unidentifiable"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("eps_"), std::string::npos) << e.what();
  }
}

TEST(Calibration, CalibratedRobotFileIsTheCalibratedArm) {
  const Campaign c = campaign("ta40", 21, false, Measurement::Position);
  const auto& model = c.robot->model();
  const auto result = kinegen::calibrate(*c.robot, measure(c, random_poses(model, 80, 22), Measurement::Position, 0.05, 23), {});
  const std::string text = kinegen::calibrated_robot_text(model, result.errors, "test");
  const auto calibrated = kinegen::parse_robot_text(text, "calibrated.yaml");
  for (const auto& q : random_poses(model, 50, 24)) {
    const Eigen::Isometry3d a = kinegen::numeric::fk(calibrated, q);
    const Eigen::Isometry3d b = c.robot->fk_errors(q, result.errors);
    EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  // Writing again replaces the section instead of adding a second one.
  const std::string again = kinegen::calibrated_robot_text(calibrated, Eigen::VectorXd::Zero(result.errors.size()), "again");
  EXPECT_EQ(again.find("errors:"), again.rfind("errors:"));
  const auto reread = kinegen::parse_robot_text(again, "again.yaml");
  EXPECT_LE((reread.errors - calibrated.errors).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeasurementFile, BadFilesNameLineAndColumn) {
  const auto model = kinegen::load_robot("ta40")->model();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "kinegen_meas";
  std::filesystem::create_directories(dir);
  const std::string header = "q1,q2,q3,q4,q5,q6,x,y,z\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {header + "0,0,0,0,0,0,1,2\n", "row has 8 columns"},
      {header + "0,0,zero,0,0,0,1,2,3\n", "q3: 'zero' is not a number"},
      {header + "0,0,0,0,0,0,nan,2,3\n", "x: must be finite"},
      {"q1,q2,x,y,z\n0,0,1,2,3\n", "columns"},
      {header, "no data rows"},
  };
  for (const auto& [text, fragment] : cases) {
    std::ofstream(dir / "m.csv") << text;
    try {
      kinegen::read_measurements((dir / "m.csv").string(), model, nullptr);
      ADD_FAILURE() << "no error for: " << fragment;
    } catch (const kinegen::MeasurementFileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.csv:"), std::string::npos) << e.what();
    }
  }
  std::ofstream(dir / "m.csv") << header << "3,0,0,0,0,0,1,2,3\n";
  std::vector<std::string> warnings;
  kinegen::read_measurements((dir / "m.csv").string(), model, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("joint 1"), std::string::npos);
}

}  // namespace

namespace {

TEST(Calibration, Puma560PoseMeasurementsReachTheNoiseFloor) {
  const double noise = 1e-4;  // m
  const Campaign c = campaign("puma560", 31, false, Measurement::Pose);
  const auto& model = c.robot->model();
  const auto planned = kinegen::plan_poses(model, Measurement::Pose, 100, kinegen::ObservabilityIndex::O1, 32);
  const auto holdout = random_poses(model, 1000, 33);
  const auto result = kinegen::calibrate(*c.robot, measure(c, planned, Measurement::Pose, noise, 34), {});
  const double calibrated = held_out_error(c, result.errors, holdout);
  const double nominal = held_out_error(c, Eigen::VectorXd::Zero(c.truth.size()), holdout);
  const double predicted = predicted_error(c, result, holdout);
  EXPECT_EQ(result.identifiability.kept.size(), 30u);
  EXPECT_LT(calibrated, 1.5 * predicted) << calibrated << " predicted " << predicted;
  EXPECT_LT(20 * calibrated, nominal) << calibrated << " nominal " << nominal;
}

}  // namespace

namespace {

// ISO 9283 on a campaign with repeated poses: three configurations measured 30
// times each with Gaussian noise sigma per coordinate. RP = mean(l) + 3 S_l is
// about 3.6 sigma for a 3-D Gaussian (mean distance 1.596 sigma, spread 0.673
// sigma); AP drops from the nominal model's miss to about sigma / sqrt(30).
TEST(Iso9283, RepeatabilityAndAccuracyOfRepeatedPoses) {
  const Campaign c = campaign("ta40", 4, false, Measurement::Position);
  const auto distinct = random_poses(c.robot->model(), 3, 9);
  std::vector<Eigen::VectorXd> qs;
  for (int cycle = 0; cycle < 30; ++cycle) qs.insert(qs.end(), distinct.begin(), distinct.end());
  const double sigma = 0.05;
  const kinegen::Measurements m = measure(c, qs, Measurement::Position, sigma, 3);
  const auto groups = kinegen::iso9283_repeated_poses(*c.robot, c.truth, m);
  ASSERT_EQ(groups.size(), 3u);
  for (const auto& g : groups) {
    EXPECT_EQ(g.rows.size(), 30u);
    EXPECT_GT(g.repeatability, 2.8 * sigma);
    EXPECT_LT(g.repeatability, 4.4 * sigma);
    EXPECT_LT(g.accuracy_calibrated, 4 * sigma / std::sqrt(30.0));
    EXPECT_GT(g.accuracy_nominal, 10 * g.accuracy_calibrated);
  }
  EXPECT_TRUE(kinegen::iso9283_repeated_poses(*c.robot, c.truth, measure(c, distinct, Measurement::Position, sigma, 3)).empty());
}

}  // namespace

namespace {

// The sagging TA-40's compliance: 2e-7 rad per (unit mass x mm), about 1 mrad at
// full reach, and 4e-7 on joint 3.
kinegen::JointTerms ta40_sag(int dof) {
  kinegen::JointTerms sag;
  sag.compliance = Eigen::VectorXd::Constant(dof, 2e-7);
  sag.compliance[2] = 4e-7;
  return sag;
}

// Compliance only (no harmonics), every identifiable joint's within 3 of its
// standard deviations of the truth, and at least 3 of them identifiable.
void expect_compliance_within_its_uncertainty(const kinegen::CalibrationResult& r, const kinegen::JointTerms& truth) {
  ASSERT_EQ(r.joint_terms.compliance.size(), truth.compliance.size());
  EXPECT_EQ(r.joint_terms.sine.size(), 0);
  int identified = 0;
  for (int i = 0; i < truth.compliance.size(); ++i) {
    const double sd = r.joint_terms_stddev.compliance[i];
    if (sd == 0) continue;  // not identifiable (e.g. joint 1's vertical axis carries no gravity torque)
    ++identified;
    std::printf("  joint %d compliance %.4g +- %.2g (true %.4g)\n", i + 1, r.joint_terms.compliance[i], sd, truth.compliance[i]);
    EXPECT_LT(std::abs(r.joint_terms.compliance[i] - truth.compliance[i]), 3 * sd + 1e-12);
  }
  EXPECT_GE(identified, 3);
}

// A TA-40 that sags like a hydraulic arm: joint compliance under gravity on top
// of its geometric errors. Cross-validation keeps the compliance terms (and no
// harmonics); the identified compliance matches the truth within 3 of its
// reported standard deviations; the held-out error drops to the noise. The same
// campaign without sag keeps no terms.
TEST(JointTerms, ComplianceIdentifiedFromASaggingArmWithinItsUncertainty) {
  const Campaign c = campaign("ta40", 6, false, Measurement::Position);
  const kinegen::ChainModel& model = c.robot->model();
  const kinegen::JointTerms sag = ta40_sag(model.dof());
  const auto poses = kinegen::plan_poses(model, Measurement::Position, 120, kinegen::ObservabilityIndex::O1, 3);
  std::mt19937_64 rng(4);
  kinegen::SimulationOptions sim;
  sim.noise = 0.02;
  sim.terms = sag;
  const kinegen::Measurements m = kinegen::simulate_measurements(*c.robot, c.truth, poses, sim, rng);
  kinegen::CalibrationOptions options;
  options.terms = kinegen::JointTermSet::Auto;
  const kinegen::CalibrationResult r = kinegen::calibrate(*c.robot, m, options);
  for (const auto& t : r.term_selection)
    std::printf("  terms %-22s cross-validated RMS %.4f mm%s\n", t.name.c_str(), t.cv_rms, t.chosen ? "  (chosen)" : "");
  expect_compliance_within_its_uncertainty(r, sag);
  const auto held = random_poses(model, 60, 21);
  std::mt19937_64 rng2(5);
  kinegen::SimulationOptions exact;
  exact.terms = sag;
  const kinegen::Measurements truth = kinegen::simulate_measurements(*c.robot, c.truth, held, exact, rng2);
  const double with_terms = kinegen::position_errors(*c.robot, r.errors, truth, r.joint_terms).rms;
  kinegen::CalibrationOptions geometric;
  const double without = kinegen::position_errors(*c.robot, kinegen::calibrate(*c.robot, m, geometric).errors, truth).rms;
  std::printf("sagging TA-40, held-out error against the true arm: %.4f mm with compliance, %.4f mm geometric only\n", with_terms,
              without);
  EXPECT_LT(with_terms, 0.5 * without);
  // No sag: cross-validation keeps no terms.
  kinegen::SimulationOptions rigid;
  rigid.noise = 0.02;
  const kinegen::Measurements plain = kinegen::simulate_measurements(*c.robot, c.truth, poses, rigid, rng);
  const kinegen::CalibrationResult none = kinegen::calibrate(*c.robot, plain, options);
  EXPECT_TRUE(none.joint_terms.empty());
}

}  // namespace

namespace {

// Gear eccentricity on a UR10 whose measured point lies on the last joint's
// axis (the T-Mac 93 mm along the flange z): the harmonics of joints 1 to 5 are
// identified within their uncertainty; joint 6's, which turn the point about
// itself, are no term at all (not a column fitted to rounding).
TEST(JointTerms, HarmonicsOfARollThroughTheMeasuredPointAreNoTerm) {
  const auto robot = kinegen::load_robot(std::string(KINEGEN_SOURCE_DIR) + "/examples/python/ur10.yaml");
  const kinegen::ChainModel& model = robot->model();
  kinegen::JointTerms eccentric;
  eccentric.sine = Eigen::VectorXd::Constant(model.dof(), 3e-4);
  eccentric.cosine = Eigen::VectorXd::Constant(model.dof(), -2e-4);
  std::mt19937_64 rng(8);
  kinegen::SimulationOptions sim;
  sim.noise = 0.01;
  sim.terms = eccentric;
  const auto m = kinegen::simulate_measurements(*robot, Eigen::VectorXd::Zero(kinegen::error_parameter_count(model.dof())),
                                                random_poses(model, 300, 9), sim, rng);
  kinegen::CalibrationOptions options;
  options.terms = kinegen::JointTermSet::Harmonics;
  const kinegen::CalibrationResult r = kinegen::calibrate(*robot, m, options);
  ASSERT_EQ(r.joint_terms.sine.size(), model.dof());
  EXPECT_EQ(r.joint_terms_stddev.sine[5], 0.0);
  EXPECT_EQ(r.joint_terms_stddev.cosine[5], 0.0);
  EXPECT_EQ(r.joint_terms.sine[5], 0.0);
  for (int i = 1; i < 5; ++i) {  // joint 1's harmonics trade with the base errors: not asserted
    const double sd = r.joint_terms_stddev.sine[i];
    EXPECT_GT(sd, 0) << "joint " << i + 1;
    EXPECT_LT(std::abs(r.joint_terms.sine[i] - 3e-4), 4 * sd + 1e-9) << "joint " << i + 1;
  }
}

}  // namespace

namespace {

// The sagging TA-40 measured by a tracker half a turn and metres away: the
// compliance identified with the tracker frame and the geometric errors in one
// solve (cross-validation keeps compliance, no harmonics), within 3 of its
// standard deviations of the truth; the residual down to the noise.
TEST(JointTerms, ComplianceIdentifiedInASensorFrameWithinItsUncertainty) {
  const Campaign c = campaign("ta40", 6, false, Measurement::Position);
  const kinegen::ChainModel& model = c.robot->model();
  kinegen::SimulationOptions sim;
  sim.noise = 0.02;
  sim.terms = ta40_sag(model.dof());
  std::mt19937_64 rng(4);
  const auto poses = kinegen::plan_poses(model, Measurement::Position, 120, kinegen::ObservabilityIndex::O1, 3);
  const kinegen::Measurements world = kinegen::simulate_measurements(*c.robot, c.truth, poses, sim, rng);
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();  // world_from_sensor
  S.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(0.3, -0.2, 1).normalized()).toRotationMatrix();
  S.translation() = Eigen::Vector3d(4000, -2500, 800);
  kinegen::CalibrationOptions options;
  options.terms = kinegen::JointTermSet::Auto;
  const kinegen::SeriesCalibration r =
      kinegen::calibrate_with_sensor_frames(*c.robot, {kinegen::to_world(world, S.inverse())}, options);
  expect_compliance_within_its_uncertainty(r.arm, sim.terms);
  EXPECT_LT(r.arm.rms_after, 1.5 * sim.noise * std::sqrt(3.0));  // down to the noise
}

}  // namespace

namespace {

// The joint-term sets' words go both ways in the library (the CLI and Python
// use them): "all" is what to_string gives and what the parser takes.
TEST(Calibration, JointTermSetWordsGoBothWays) {
  for (kinegen::JointTermSet t : {kinegen::JointTermSet::None, kinegen::JointTermSet::Compliance,
                                  kinegen::JointTermSet::Harmonics, kinegen::JointTermSet::All, kinegen::JointTermSet::Auto}) {
    EXPECT_EQ(kinegen::joint_term_set_from_string(kinegen::to_string(t)), t) << kinegen::to_string(t);
  }
  EXPECT_STREQ(kinegen::to_string(kinegen::JointTermSet::All), "all");
  EXPECT_FALSE(kinegen::joint_term_set_from_string("compliance+harmonics").has_value());
}

}  // namespace

// jacobian_at is the derivative of fk_errors in q (central differences), for
// revolute and prismatic joints, DH and URDF chains, with errors in every frame.
TEST(Calibration, JacobianAtIsTheDerivativeOfTheArmWithErrors) {
  for (const std::string name : {"ta40", "stanford", "ur5e", "panda"}) {
    const Campaign c = campaign(name, 7, false, Measurement::Pose);
    const auto& model = c.robot->model();
    for (const Eigen::VectorXd& q : random_poses(model, 5, 11)) {
      const Eigen::MatrixXd J = kinegen::jacobian_at(*c.robot, q, c.truth);
      ASSERT_EQ(J.rows(), 6);
      ASSERT_EQ(J.cols(), model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        const double h = 1e-6;
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += h;
        minus[i] -= h;
        const Eigen::Isometry3d a = c.robot->fk_errors(plus, c.truth), b = c.robot->fk_errors(minus, c.truth);
        const Eigen::Vector3d v = (a.translation() - b.translation()) / (2 * h);
        const Eigen::AngleAxisd w(a.linear() * b.linear().transpose());
        EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-6 * model.reach()) << name << " joint " << i;
        EXPECT_LT((J.block<3, 1>(3, i) - w.angle() * w.axis() / (2 * h)).norm(), 1e-6) << name << " joint " << i;
      }
      // Without errors it is the nominal Jacobian.
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.truth.size());
      EXPECT_LT((kinegen::jacobian_at(*c.robot, q, zero) - c.robot->jacobian(q)).norm(), 1e-9 * model.reach()) << name;
    }
  }
}
