// What a calibration writes is what it fitted (issue 38): a calibrated robot
// file, YAML or URDF, with any set of joint terms, read back as every command
// reads it, gives the reported fit on the training rows; terms the data do not
// determine are left out and named; a solve that ends worse than it started is
// no calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <ostream>
#include <random>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

// An arm with hidden errors that sags (compliance 2e-3 on every joint) measured at `poses` random configurations.
Measurements sagging_campaign(const Robot& robot, int poses, std::uint64_t seed, Eigen::VectorXd* truth = nullptr) {
  const ChainModel& model = robot.model();
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd eps = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  if (truth) *truth = eps;
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < poses; ++k) qs.push_back(random_configuration(model, rng));
  SimulationOptions o;
  o.noise = 2e-5 * model.reach();
  o.terms.compliance = Eigen::VectorXd::Constant(model.dof(), 2e-3 / std::max(1.0, model.reach()));
  return simulate_measurements(robot, eps, qs, o, rng);
}

// The position RMS of the calibrated file `text` on m, read as `path` and applied as load_robot applies it.
double read_back_rms(const std::string& text, const std::string& path, const Measurements& m) {
  ChainModel model = parse_robot_text(text, path);
  const JointTerms terms = model.joint_terms;
  const auto robot = with_joint_terms(numeric_robot(std::move(model)), terms);
  return position_errors(*robot, Eigen::VectorXd::Zero(error_parameter_count(robot->model().dof())), m).rms;
}

struct Case {
  const char* robot;  // under tests/robots/
  JointTermSet terms;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.robot << " --terms " << to_string(c.terms); }

class CalibratedReadBack : public ::testing::TestWithParam<Case> {};

// A URDF with a 90 mm marker off the gripper and a prismatic lift, and a YAML
// arm with a tool offset and prismatic joints: the file's full model (geometry
// and terms) gives the RMS calibrate reported, to 1e-6 relative. Before, a
// calibrated URDF took the terms' lever arms on its own (calibrated) origins:
// 3.223e-5 m reported, 4.103e-5 m read back for compliance on mobile_arm.
TEST_P(CalibratedReadBack, ReproducesTheReportedFit) {
  const std::string path = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/" + GetParam().robot;
  const auto robot = load_robot(path);
  const Measurements m = sagging_campaign(*robot, 120, 7);
  CalibrationOptions options;
  options.terms = GetParam().terms;
  const CalibrationResult r = calibrate(*robot, m, options);
  const std::string out = std::string(::testing::TempDir()) + "/read_back." + (is_urdf_path(path) ? "urdf" : "yaml");
  const std::string text = calibrated_file_text(*robot, r, m.q, out, "test");
  const double rms = read_back_rms(text, out, m);
  EXPECT_NEAR(rms, r.rms_after, 1e-6 * r.rms_after) << to_string(options.terms);
  std::printf("%s, terms %s: reported %.6g, read back %.6g\n", GetParam().robot, to_string(options.terms), r.rms_after, rms);
  // Calibrated again from that file (its terms applied, new ones on top): the same holds.
  std::ofstream(out) << text;
  const auto calibrated = load_robot(out);
  const CalibrationResult again = calibrate(*calibrated, m, options);
  const std::string text2 = calibrated_file_text(*calibrated, again, m.q, out, "again");
  EXPECT_NEAR(read_back_rms(text2, out, m), again.rms_after, 1e-6 * again.rms_after);
}

INSTANTIATE_TEST_SUITE_P(
    FormatsAndTermSets, CalibratedReadBack,
    ::testing::Values(Case{"mobile_arm.urdf", JointTermSet::None}, Case{"mobile_arm.urdf", JointTermSet::Compliance},
                      Case{"mobile_arm.urdf", JointTermSet::Harmonics}, Case{"mobile_arm.urdf", JointTermSet::All},
                      Case{"mobile_arm.urdf", JointTermSet::Auto}, Case{"mdh_prismatic.yaml", JointTermSet::Compliance},
                      Case{"mdh_prismatic.yaml", JointTermSet::All}, Case{"mdh_prismatic.yaml", JointTermSet::Auto}),
    [](const ::testing::TestParamInfo<Case>& info) {
      const std::string robot = info.param.robot;
      return robot.substr(0, robot.find('.')) + "_" + to_string(info.param.terms);
    });

// A robot whose evaluation its file cannot hold: the numeric reference with its tool 0.1 mm off.
class ShiftedRobot final : public Robot {
 public:
  explicit ShiftedRobot(std::unique_ptr<Robot> inner) : inner_(std::move(inner)) {}
  const ChainModel& model() const override { return inner_->model(); }
  const char* backend() const override { return "shifted"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return shift(inner_->fk(q)); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return inner_->jacobian(q); }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override { return inner_->frames(q); }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    return shift(inner_->fk_errors(q, eps));
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override { return inner_->error_jacobian(q); }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override { return inner_->link_transforms(q); }

 private:
  static Eigen::Isometry3d shift(Eigen::Isometry3d T) {
    T.translation().x() += 1e-4;
    return T;
  }
  std::unique_ptr<Robot> inner_;
};

// A calibrated file that does not reproduce the fit is refused, saying by how much.
TEST(CalibratedReadBack, AFileThatDoesNotReproduceTheFitIsRefused) {
  const std::string path = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/mobile_arm.urdf";
  const ShiftedRobot robot(load_robot(path));
  const Measurements m = sagging_campaign(robot, 60, 3);
  CalibrationOptions options;
  options.terms = JointTermSet::Compliance;
  const CalibrationResult r = calibrate(robot, m, options);
  const std::string text = calibrated_robot_text(robot.model(), r.errors, r.joint_terms, "test");
  const ReadBack d = read_back(robot, r.errors, r.joint_terms, text, "x.urdf", m.q);
  EXPECT_NEAR(d.position, 1e-4, 1e-9);
  try {
    calibrated_file_text(robot, r, m.q, "x.urdf", "test");
    FAIL() << "accepted";
  } catch (const CalibrationFailure& e) {
    EXPECT_NE(std::string(e.what()).find("does not reproduce the arm the calibration fitted (0.0001 m"), std::string::npos)
        << e.what();
  }
}

}  // namespace
